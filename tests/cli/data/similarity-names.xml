<?xml version="1.0" encoding="UTF-8"?>
<!-- Expression names that CSV must quote and Markdown must escape (tests/cli/similarity.sh).
     SPDX-License-Identifier: GPL-3.0-or-later -->
<library name="names">
  <expression name="odd,name"><fap num="31" value="10"/></expression>
  <expression name="say&quot;hi&quot;"><fap num="31" value="11"/></expression>
  <expression name="pipe|d"><fap num="31" value="13"/></expression>
</library>
