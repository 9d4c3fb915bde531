<library name="x"><expression name="a"><notes>  &amp; &lt; wrapped   text

</notes><fap num="68" name="raise_r_ear" value="-0.5"/></expression><expression name="a"/></library>