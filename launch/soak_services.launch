<launch>
  <!-- The part of grasp_mission.launch's graph that serves every mission of a soak
       (scripts/experiment soak): pre-sensing and the physical-prior service on the simulator's
       clock, with its knowledge base, kept up while grasp_mission.launch presensing:=false brings
       the simulator, the onboard nodes and the mission up and down once per mission on the same
       master. The simulator's clock starts again at 0 with each mission: pre-sensing drops its
       frames after each request (release_camera_when_idle) and tf clears its buffer on the jump
       back. -->
  <arg name="backend" default="knowledge_base"/>
  <param name="use_sim_time" value="true"/>
  <include file="$(find flyaware)/launch/presensing.launch">
    <arg name="backend" value="$(arg backend)"/>
    <arg name="release_camera_when_idle" value="true"/>
  </include>
</launch>
