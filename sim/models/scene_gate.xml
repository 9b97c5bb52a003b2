<!-- Gate and wind (Task 2): a 40 x 40 cm opening centred 1.2 m high, 6 m ahead. The lateral
     wind region (2 m before the gate) is set in the simulator's config, not here. -->
<mujoco model="scene_gate">
  <include file="world.xml"/>
  <asset>
    <material name="gate_mat" rgba="0.9 0.2 0.2 1"/>
  </asset>
  <worldbody>
    <body name="gate" pos="6 0 0">
      <geom name="gate_left" type="box" size="0.03 0.03 0.73" pos="0 0.23 0.73" material="gate_mat"/>
      <geom name="gate_right" type="box" size="0.03 0.03 0.73" pos="0 -0.23 0.73" material="gate_mat"/>
      <geom name="gate_top" type="box" size="0.03 0.26 0.03" pos="0 0 1.43" material="gate_mat"/>
      <geom name="gate_bottom" type="box" size="0.03 0.26 0.03" pos="0 0 0.97" material="gate_mat"/>
    </body>
  </worldbody>
  <include file="aerial_manipulator.xml"/>
  <include file="objects/objects.xml"/>
</mujoco>
