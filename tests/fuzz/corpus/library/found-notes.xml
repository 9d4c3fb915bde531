<library name="x"><expression name="a"><notes> #  xt
t
e</notes><fap num="66" name="raise_r_ear" value="-1.5"/></expression><expression name="`"/></library>