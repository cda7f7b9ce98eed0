<!--
  Clever standing alone on a floor: the reference model for the adapter, unit tests and mujoco-testspeed.
  Include paths in MuJoCo 2.2 resolve against the directory of the MAIN model file (also inside nested
  includes; checked with mujoco-compile), so "robot/clever_robot.xml" is relative to models/.
-->
<mujoco model="clever">
  <option timestep="0.001"/>
  <!-- Off-screen buffer large enough for 1080p renders (the 640x480 default silently crops). -->
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.56 0.58" rgb2="0.45 0.46 0.48"
             width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 5" dir="0.2 0.3 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <!-- Building contact bit 8 (see robot/clever_robot.xml): touched by wheels, casters, chassis, gripper. -->
    <geom name="floor" type="plane" size="10 10 0.1" material="floor_mat" group="0" contype="8" conaffinity="0"/>
  </worldbody>

  <include file="robot/clever_robot.xml"/>

  <!-- home: platform at rest on the floor (base z and pitch: the rest state `clever settle models/clever.xml`
       prints; the sprung casters let it sink 0.16 mm and pitch 0.17 mrad), arm in the preferred
       posture (see models/README.md): TCP about 0.85 m ahead of P at 0.95 m height, gripper horizontal
       pointing along +x of P, elbow bent about 95 deg, wrist pitched -30 deg, gripper half open.
       qpos: base_free(x y z qw qx qy qz) wheel_l wheel_r j1..j7 finger_l finger_r pan tilt
       ctrl: wheel_l wheel_r a1..a7 gripper pan tilt -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001588937 0.9999999964 0.0000000001 0.0000851406 0
               0 0
               0 0.45 0 1.65 0 -0.5292037 0
               0.025 0.025
               0 0.38"
         ctrl="0 0  0 0.45 0 1.65 0 -0.5292037 0  0.025  0 0.38"/>
  </keyframe>
</mujoco>
