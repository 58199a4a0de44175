<?xml version="1.0"?>
<!-- The simulated washing arm of bathassist: a shoulder-elbow-wrist arm with a sponge tool, as
     collision shapes only (what the camera sees and the self-filter masks). Lengths in metres.
     The chain must be base -> upper arm -> forearm -> wrist -> tool: devices/robot_model.h reads
     the shoulder position from the first joint, the upper arm and forearm lengths from the next
     two, and the wrist-to-tool offset from the last; the tool link's frame is the tool pose the
     arm executes (z axis towards the skin). Each link's shapes are placed in its own frame; the
     upper arm and forearm frames have their z axis along the link. -->
<robot name="bathassist_arm">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <link name="upper_arm">
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.50"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.45"/></geometry>
    </collision>
  </link>
  <link name="wrist">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <link name="sponge_tool">
    <!-- shaft from the wrist to the sponge, then the sponge; its face towards the skin is at z = 0 -->
    <collision>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.07 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="50" velocity="1.5"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.50" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="30" velocity="1.5"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="10" velocity="2.0"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="wrist"/>
    <child link="sponge_tool"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
  </joint>
</robot>
