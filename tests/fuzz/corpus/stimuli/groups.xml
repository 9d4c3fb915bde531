<stimuli>
<each type="modulated" factor="0.5" expressions="a b/c"/>
<pairs type="qualified" expressions="x y z"/>
</stimuli>
