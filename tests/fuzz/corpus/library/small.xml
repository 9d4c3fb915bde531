<library name="seed">
  <expression name="a">
    <source>seed</source>
    <fap num="31" value="120"/>
    <fap num="59"><trapezoid a="1" b="2" c="3" d="4" h="0.5"/></fap>
    <fap num="19"><polyline><point x="-1" mu="0"/><point x="0" mu="1"/><point x="3" mu="0"/></polyline></fap>
  </expression>
  <expression name="b"/>
</library>
