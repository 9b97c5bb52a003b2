<launch>
  <!-- Pre-sensing (paper Sec. III-A): the presensing node on the realsense2_camera topics and the
       physical-prior service. backend:=vlm uses an OpenAI-compatible API at base_url with the key
       from the environment variable api_key_env (or the file api_key_file); it falls back to the
       knowledge base. prompt:= pre-senses once on the first RGB-D frame. -->
  <arg name="backend" default="knowledge_base"/>          <!-- knowledge_base | vlm -->
  <arg name="base_url" default="https://api.openai.com/v1"/>
  <arg name="model" default="gpt-4o-mini"/>
  <arg name="api_key_env" default="OPENAI_API_KEY"/>
  <arg name="api_key_file" default=""/>
  <arg name="timeout_s" default="8.0"/>
  <arg name="retries" default="1"/>
  <arg name="prompt" default=""/>
  <arg name="mask_server_url" default=""/>                 <!-- a Grounded-SAM-style server (mask_client.h); "" = classical -->
  <arg name="config_file" default="$(find flyaware)/config/presensing.yaml"/>
  <arg name="knowledge_base_file" default="$(find flyaware)/config/knowledge_base.yaml"/>
  <arg name="nodelets" default="false"/>                    <!-- as nodelets in onboard_manager -->
  <arg name="launch_prefix" default=""/>                    <!-- the presensing node's (e.g. a start delay, for tests) -->
  <arg name="release_camera_when_idle" default="false"/>
  <arg name="respawn" default="false"/>                      <!-- true: presensing respawns when it dies (not required) -->
  <arg name="prior_server" default="true"/>                 <!-- false: no physical_prior_server (presensing uses its local knowledge base) -->   <!-- drop the image subscriptions between requests -->

  <node if="$(arg prior_server)" name="physical_prior_server" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'physical_prior_server')"
        args="$(eval 'load flyaware/physical_prior_server onboard_manager' if nodelets else '')" output="screen" required="true">
    <param name="backend" value="$(arg backend)"/>
    <param name="knowledge_base_file" value="$(arg knowledge_base_file)"/>
    <param name="base_url" value="$(arg base_url)"/>
    <param name="model" value="$(arg model)"/>
    <param name="api_key_env" value="$(arg api_key_env)"/>
    <param name="api_key_file" value="$(arg api_key_file)"/>
    <param name="timeout_s" value="$(arg timeout_s)"/>
    <param name="retries" value="$(arg retries)"/>
  </node>
  <node name="presensing" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'presensing')"
        args="$(eval 'load flyaware/presensing onboard_manager' if nodelets else '')" output="screen"
        required="$(eval 'false' if respawn else 'true')" respawn="$(arg respawn)"
        launch-prefix="$(arg launch_prefix)">
    <param name="config_file" value="$(arg config_file)"/>
    <param name="knowledge_base_file" value="$(arg knowledge_base_file)"/>
    <param name="prompt" value="$(arg prompt)"/>
    <param name="mask_server_url" value="$(arg mask_server_url)"/>
    <param name="release_camera_when_idle" value="$(arg release_camera_when_idle)"/>
  </node>
</launch>
