<!--
  Grasping an unknown workpiece: the robot on a floor with a stand in front of it carrying a 3.2 kg box with an
  off-centre centre of gravity, and a second stand (`place_stand`) to put it on. At home (models/README.md) the
  half-open gripper (50 mm between the pads) surrounds the 40 mm wide box, pads 20 mm below its top:
  SetGripperOpening(0) grips it (100 N per finger) and switches the gripper's hold on (the connects below);
  opening switches it off.
  For a full calibration first, start the platform backed off (CleverSim::Reset with base x = -0.4: the box
  is then 0.4 m ahead of the fingers), calibrate, drive forward 0.4 m, close, lift and back off.
  Include path relative to this file's directory (MuJoCo 2.2 resolves includes against the main model file).
  The centre of gravity is off-centre through a non-colliding 1.2 kg insert (the robot file's
  <compiler inertiafromgeom="true"> makes MuJoCo ignore <inertial>). True values: CleverSim::DistalMass("workpiece")
  once it is held.
  qpos: robot (20, as models/clever.xml) + workpiece free joint (7) = 27.
-->
<mujoco model="grasp_workpiece">
  <option timestep="0.001"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.56 0.58" rgb2="0.45 0.46 0.48"
             width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10" reflectance="0.05"/>
    <material name="stand_mat" rgba="0.35 0.38 0.42 1"/>
    <material name="workpiece_mat" rgba="0.2 0.45 0.75 1"/>
    <material name="workpiece_insert_mat" rgba="0.25 0.25 0.28 1"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 5" dir="0.2 0.3 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="floor_mat" group="0" contype="8" conaffinity="0"/>
    <!-- Stand: static furniture (contact bit 1), 120 x 120 mm column, top at 0.8755 m under the workpiece. -->
    <body name="stand" pos="0.859 0 0">
      <geom name="stand_top" type="box" size="0.06 0.06 0.43775" pos="0 0 0.43775" material="stand_mat"
            contype="1" conaffinity="0"/>
    </body>
    <!-- Place stand: the same column turned 0.5 rad about the arm's j1 axis (x = 0.12 m in P), so that the home
         posture with j1 + 0.5 rad puts the workpiece on it exactly as it stands on `stand`
         (scenarios/grasp_lift_place_release.yaml). 0.37 m from `stand`, clear of the calibration poses. -->
    <body name="place_stand" pos="0.76853 0.35430 0" quat="0.96891242 0 0 0.24740396">
      <geom name="place_stand_top" type="box" size="0.06 0.06 0.43775" pos="0 0 0.43775" material="stand_mat"
            contype="1" conaffinity="0"/>
    </body>
  </worldbody>

  <include file="../robot/clever_robot.xml"/>

  <!-- After the robot, so that the robot keeps qpos 0-19. -->
  <worldbody>
    <!-- Workpiece: 85 x 40 x 120 mm (x along the approach at home, y across the jaw, z up) box of 2.0 kg
         standing on the stand, centre 5 mm beyond the TCP and 20 mm below it; plus a 1.2 kg insert forward,
         left and low: centre of gravity (9.4, 3.0, -11.3) mm from the box centre. Free object: contype 4,
         conaffinity 15. -->
    <body name="workpiece" pos="0.859 0 0.9355">
      <freejoint name="workpiece_free"/>
      <geom name="workpiece_geom" type="box" size="0.0425 0.02 0.06" mass="2.0" contype="4" conaffinity="15"
            material="workpiece_mat"/>
      <geom name="workpiece_insert" type="box" size="0.015 0.012 0.02" pos="0.025 0.008 -0.03" mass="1.2"
            contype="0" conaffinity="0" material="workpiece_insert_mat"/>
    </body>
  </worldbody>

  <equality>
    <!-- The gripper's switched hold (CleverSim::SetGripperOpening): off until the closed jaws press on the
         workpiece with 50 N per finger, then anchored where it is (three non-collinear connects: a weld's
         torque would reach the F/T sensor wrong in MuJoCo 2.2.2); off again when the jaws open. -->
    <connect name="workpiece_hold_tcp" body1="gripper" body2="workpiece" anchor="0 0 0.155" solref="0.004 1"
             active="false"/>
    <connect name="workpiece_hold_y" body1="gripper" body2="workpiece" anchor="0 0.05 0.155" solref="0.004 1"
             active="false"/>
    <connect name="workpiece_hold_x" body1="gripper" body2="workpiece" anchor="0.05 0 0.155" solref="0.004 1"
             active="false"/>
  </equality>

  <!-- home: robot as in models/clever.xml, gripper half open around the workpiece, which rests on the stand
       (the rest state `clever settle models/scenes/grasp_workpiece.xml` prints).
       qpos: base_free(7) wheels(2) j1..j7 fingers(2) pan tilt, workpiece_free(7) -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001588937 0.9999999964 0.0000000001 0.0000851406 0
               0 0
               0 0.45 0 1.65 0 -0.5292037 0
               0.025 0.025
               0 0.38
               0.8590654619 0.0000964445 0.9352850035 0.9999995274 -0.0008044121 0.0005459849 0.0000001086"
         ctrl="0 0  0 0.45 0 1.65 0 -0.5292037 0  0.025  0 0.38"/>
  </keyframe>
</mujoco>
