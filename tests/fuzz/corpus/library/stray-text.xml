<library name='x'>
<expression name='a'>
<fap num='31' value='1'/>
stray
<fap num='32'/>
</expression>
<expression name='b'/>
text
</library>
