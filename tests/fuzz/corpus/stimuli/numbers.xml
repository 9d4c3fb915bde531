<stimuli><envelope attack="1e308" fps="-1"/><stimulus id="q" type="modulated" expression="j" factor="nan"/></stimuli>
