<!-- Open floor: hover, hover benchmark (Table II) and system identification. -->
<mujoco model="scene_hover">
  <include file="world.xml"/>
  <include file="aerial_manipulator.xml"/>
  <include file="objects/objects.xml"/>
</mujoco>
