<?xml version="1.0" encoding="UTF-8"?>
<library name="small">
  <expression name="sad">
    <source>Greta 2.0 face library faces.xml, action units from aus.xml and fbaus.xml</source>
    <notes>Greta class faceexp; actions: AU1*0.5 AU15:LEFT AU4</notes>
    <fap num="31" name="raise_l_i_eyebrow" value="-10"/>
    <fap num="32" name="raise_r_i_eyebrow" value="50"/>
    <fap num="37" name="squeeze_l_eyebrow" value="40"/>
    <fap num="59" name="raise_l_cornerlip_o" value="-80"/>
  </expression>
  <expression name="frown">
    <source>Greta 2.0 face library fbfaces.xml, action units from aus.xml and fbaus.xml</source>
    <notes>Greta class faceexp; actions: AU4</notes>
    <fap num="31" name="raise_l_i_eyebrow" value="-60"/>
    <fap num="37" name="squeeze_l_eyebrow" value="40"/>
  </expression>
</library>
