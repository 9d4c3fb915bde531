<library name="heado_lslrEed">
  <expression name="a">
    <source>##########ed</source>
  </expression>
  <expression name="b"/>
</library>
