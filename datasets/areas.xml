<?xml version="1.0" encoding="UTF-8"?>
<!-- The facial areas of the model (paper section 5; MODEL.md section 1): which FAPs belong to which
     area F1..F8. Two maps: "masking" is used when composing masked (and fake, inhibited) expressions,
     "superposition" for the other compositions; they differ only in how the lip FAPs are split
     between the upper and the lower lip. FAPs 41/42 (lift cheek) are with the lower eyelids, where
     the orbicularis oculi signal of felt joy shows. Schema: areas.rng. Define another partition in
     a copy of this file (fface_areamap_load). -->
<areas>
  <map name="masking">
    <area name="brows" faps="31 32 33 34 35 36 37 38"/>
    <area name="upper_eyelids" faps="19 20"/>
    <area name="eyes" faps="23 24 25 26 27 28 29 30"/>
    <area name="lower_eyelids" faps="21 22 41 42"/>
    <area name="nose" faps="61 62 63 64"/>
    <area name="cheeks" faps="39 40"/>
    <area name="upper_lip" faps="3 4 5 6 7 8 9 10 11 12 13 16 17 53 54 59 60"/>
    <area name="lower_lip" faps="51 52 55 56 57 58"/>
  </map>
  <map name="superposition">
    <area name="brows" faps="31 32 33 34 35 36 37 38"/>
    <area name="upper_eyelids" faps="19 20"/>
    <area name="eyes" faps="23 24 25 26 27 28 29 30"/>
    <area name="lower_eyelids" faps="21 22 41 42"/>
    <area name="nose" faps="61 62 63 64"/>
    <area name="cheeks" faps="39 40"/>
    <area name="upper_lip" faps="3 4 6 7 8 9 12 13 17 51 53 54 55 56 59 60"/>
    <area name="lower_lip" faps="5 10 11 16 52 57 58"/>
  </map>
</areas>
