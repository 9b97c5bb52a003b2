<!-- Pick and place (Task 1, Table III): a table 3 m ahead of the take-off point and a drop
     table 5 m beyond it. The scenario puts the object on the first table's top (z = 0.75 m). -->
<mujoco model="scene_table">
  <include file="world.xml"/>
  <worldbody>
    <body name="table" pos="3 0 0.375">
      <geom name="table_top" type="box" size="0.4 0.4 0.375" material="table_mat" contype="3" conaffinity="3"/>
    </body>
    <body name="drop_table" pos="8 0 0.375">
      <geom name="drop_table_top" type="box" size="0.4 0.4 0.375" material="table_mat" contype="3" conaffinity="3"/>
    </body>
  </worldbody>
  <include file="aerial_manipulator.xml"/>
  <include file="objects/objects.xml"/>
</mujoco>
