<library name='x'>
<expression name='a'><notes>n</notes><fap num='31'><polyline/></fap><fap num='3'/></expression>
<expression name='a'/>
</library>
