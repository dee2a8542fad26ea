<!-- The ArUco plate alone, seen at about 50 deg from 1.15 m (registration test). -->
<mujoco model="marker_tilted">
  <compiler angle="radian" texturedir="../../../scenes/textures"/>
  <size njmax="500" nconmax="100"/>
  <visual><global offwidth="640" offheight="480"/><map znear="0.01" zfar="20"/><quality offsamples="0"/></visual>
  <asset>
    <texture name="aruco" type="2d" file="aruco_4x4_50_id0.png"/>
    <material name="aruco" texture="aruco" texrepeat="1 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" contype="0" conaffinity="0" type="plane" size="2 2 0.1" rgba="0.6 0.5 0.4 1"/>
    <body name="marker" pos="0.03 -0.02 0.01" euler="0 0 0.3">
      <geom name="marker_plate" contype="0" conaffinity="0" type="box" size="0.07 0.07 0.001" rgba="1 1 1 1"/>
      <geom name="marker_face" contype="0" conaffinity="0" type="plane" pos="0 0 0.00105" size="0.07 0.07 0.01" material="aruco"/>
      <site name="marker_centre" pos="0 0 0.001" size="0.005"/>
    </body>
    <camera name="kinect" pos="0.03 -0.9 0.75" xyaxes="1 0 0 0 0.64 0.77" fovy="45"/>
  </worldbody>
</mujoco>
