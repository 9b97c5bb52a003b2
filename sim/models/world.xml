<!-- Shared world: floor, lights, rendering settings (offscreen 640x480, no MSAA). -->
<mujoco model="world">
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="0"/>
    <map znear="0.05" zfar="60"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>
  <!-- extent 1 m: znear 5 cm, zfar 60 m in metres (PLATFORM.md depth formula). -->
  <statistic extent="1" center="0 0 0.5"/>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.42 0.44 0.46"
             width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="20 20" reflectance="0"/>
    <material name="table_mat" rgba="0.55 0.56 0.58 1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="0.2 0.3 -1" diffuse="0.6 0.6 0.6"
           castshadow="false"/>
    <geom name="floor" type="plane" size="40 40 0.1" material="floor_mat" contype="3" conaffinity="3"
          friction="0.9 0.01 0.001"/>
  </worldbody>
</mujoco>
