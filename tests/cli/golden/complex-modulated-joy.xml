<?xml version="1.0" encoding="UTF-8"?>
<library name="joy-modulated-2">
  <expression name="joy-modulated-2">
    <source>fuzzyface complex modulated joy --factor 2</source>
    <fap num="3" name="open_jaw"><trapezoid a="0" b="0" c="120" d="150"/></fap>
    <fap num="21" name="close_b_l_eyelid"><trapezoid a="36" b="56" c="80" d="100"/></fap>
    <fap num="22" name="close_b_r_eyelid"><trapezoid a="36" b="56" c="80" d="100"/></fap>
    <fap num="41" name="lift_l_cheek"><trapezoid a="64" b="98" c="140" d="176"/></fap>
    <fap num="42" name="lift_r_cheek"><trapezoid a="64" b="98" c="140" d="176"/></fap>
    <fap num="53" name="stretch_l_cornerlip_o"><trapezoid a="32" b="48" c="70" d="88"/></fap>
    <fap num="54" name="stretch_r_cornerlip_o"><trapezoid a="32" b="48" c="70" d="88"/></fap>
    <fap num="59" name="raise_l_cornerlip_o"><trapezoid a="136" b="210" c="300" d="376"/></fap>
    <fap num="60" name="raise_r_cornerlip_o"><trapezoid a="136" b="210" c="300" d="376"/></fap>
  </expression>
</library>
