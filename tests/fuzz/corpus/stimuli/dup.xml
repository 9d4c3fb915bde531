<stimuli><stimulus id="a" type="fake" expression="j"/><stimulus id="a" type="fake" expression="k"/></stimuli>
