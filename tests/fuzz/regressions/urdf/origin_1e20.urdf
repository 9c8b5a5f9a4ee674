<robot name="far"><link name="a"/><link name="b"/>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="1e20 0 0.0584"/>
<limit lower="0" upper="0.04" effort="1" velocity="1"/></joint></robot>
