<robot name="m"><link name="a"/><link name="b"/><link name="c"/>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
<limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
<joint name="k" type="prismatic"><parent link="a"/><child link="c"/>
<limit lower="0" upper="0.04" effort="1" velocity="1"/><mimic joint="j" multiplier="1e40"/></joint></robot>
