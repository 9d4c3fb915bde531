<?xml version="1.0" encoding="UTF-8"?>
<!-- A small library for the golden plot scripts of tests/cli/plot.sh: two smiles that differ in
     the cheeks and the eyelids, a frown, and neutral. Crisp values and given sets both occur.
     SPDX-License-Identifier: GPL-3.0-or-later -->
<library name="plot-fixture">
  <expression name="smile">
    <fap num="12" value="60"/>
    <fap num="13" value="60"/>
    <fap num="41"><trapezoid a="10" b="20" c="30" d="40"/></fap>
  </expression>
  <expression name="grin">
    <fap num="12" value="90"/>
    <fap num="13" value="80"/>
    <fap num="41"><trapezoid a="25" b="35" c="45" d="55"/></fap>
    <fap num="53" value="20"/>
  </expression>
  <expression name="frown">
    <fap num="31" value="-40"/>
    <fap num="32" value="-40"/>
    <fap num="12" value="-30"/>
    <fap num="13" value="-30"/>
  </expression>
  <expression name="neutral"/>
</library>
