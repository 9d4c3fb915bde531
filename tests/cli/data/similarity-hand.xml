<?xml version="1.0" encoding="UTF-8"?>
<!-- Three expressions whose similarities are computed by hand in tests/cli/similarity.sh (with the
     ranges of similarity-hand-ranges.csv: every FAP range [-15, 15], so a crisp x becomes the
     trapezoid (x-3, x-1, x+1, x+3)). SPDX-License-Identifier: GPL-3.0-or-later -->
<library name="hand">
  <expression name="A">
    <fap num="19" value="2"/>
    <fap num="31"><trapezoid a="0" b="2" c="4" d="6"/></fap>
    <fap num="59" value="3"/>
  </expression>
  <expression name="B">
    <fap num="31"><trapezoid a="1" b="2" c="4" d="5"/></fap>
  </expression>
  <expression name="neutral"/>
</library>
