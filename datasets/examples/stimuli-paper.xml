<?xml version="1.0" encoding="UTF-8"?>
<!-- The complex expressions of the paper's figures (§5.3), plus a qualifier and a modulation, and the
     masked expressions of three emotions under each other: `fuzzyface stimuli` turns each stimulus
     into a .fap animation and a library entry. SPDX-License-Identifier: GPL-3.0-or-later -->
<stimuli name="paper-figures" seed="7">
  <options winner-take-all="false" undecided="fake"/>
  <envelope attack="0.4" sustain="1.2" release="0.4" fps="25"/>
  <!-- Figure 5: disappointment masked by joy -->
  <stimulus id="figure5" type="masked" felt="disappointment" fake="joy"/>
  <!-- Figure 6: inhibited contempt (first row), fake sadness (second row) -->
  <stimulus id="figure6-inhibited-contempt" type="inhibited" expression="contempt"/>
  <stimulus id="figure6-fake-sadness" type="fake" expression="sadness"/>
  <stimulus id="sadness-with-smile" type="qualified" felt="sadness" with="joy"/>
  <stimulus id="anger-intensified" type="modulated" expression="anger" factor="1.5"/>
  <pairs type="masked" expressions="anger joy sadness"/>
  <each type="fake" expressions="joy fear"/>
</stimuli>
