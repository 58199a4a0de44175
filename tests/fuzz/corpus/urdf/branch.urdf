<robot name="b"><link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link><link name="b"/><link name="c"/>
<joint name="j1" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 0.3"/></joint>
<joint name="j2" type="fixed"><parent link="a"/><child link="c"/><origin xyz="0 0 0.3"/></joint></robot>
