<!--
  Hand-over object of 0.5 kg (issue 15): an aluminium cylinder held at the TCP, the lightest object of the
  hand-over scenarios (scenarios/handover_cylinder_0_5kg.yaml) and a second shape beside the blocks.
  As payload_1kg.xml in everything else (read its comment): the robot (../robot/clever_robot.xml), the cylinder a
  free body held by three connects with non-collinear anchors, which are the gripper's switched hold
  (CleverSim::SetGripperOpening: active from the start, off when the gripper opens); contacts between the
  cylinder and the gripper and fingers excluded. The keyframe is payload_1kg.xml's posture (fingers at 0.02 m on its
  faces, the cylinder at the TCP at home), at rest: `clever settle models/scenes/handover_cylinder_0_5kg.xml
  --payload handover_cylinder` prints it.
  qpos: robot (20) + handover_cylinder_free (7) = 27.
-->
<mujoco model="handover_cylinder">
  <option timestep="0.001"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.56 0.58" rgb2="0.45 0.46 0.48"
             width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10" reflectance="0.05"/>
    <material name="payload_mat" rgba="0.75 0.77 0.8 1"/>
    <material name="payload_insert_mat" rgba="0.25 0.25 0.28 1"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 5" dir="0.2 0.3 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="floor_mat" group="0" contype="8" conaffinity="0"/>
  </worldbody>

  <include file="../robot/clever_robot.xml"/>

  <worldbody>
    <!-- A 0.5 kg aluminium cylinder, 40 mm across the fingers, 120 mm long (vertical with the gripper level),
         centred 20 mm beyond the TCP: centre of gravity on the approach axis. -->
    <body name="handover_cylinder" pos="0.12 0 1.78" quat="1 0 0 0">
      <freejoint name="handover_cylinder_free"/>
      <geom name="handover_cylinder_geom" type="cylinder" size="0.02 0.06" pos="0 0 0.02"
            quat="0.7071068 0 0.7071068 0" mass="0.5" contype="4" conaffinity="15" material="payload_mat"/>
    </body>
  </worldbody>

  <equality>
    <!-- Three point connects (anchors in the gripper frame) make a rigid hold. solref 0.004: stiff, and above
         MuJoCo's 2-timestep floor at 1 ms. -->
    <connect name="handover_cylinder_hold_tcp" body1="gripper" body2="handover_cylinder" anchor="0 0 0.155" solref="0.004 1"/>
    <connect name="handover_cylinder_hold_y" body1="gripper" body2="handover_cylinder" anchor="0 0.05 0.155" solref="0.004 1"/>
    <connect name="handover_cylinder_hold_x" body1="gripper" body2="handover_cylinder" anchor="0.05 0 0.155" solref="0.004 1"/>
  </equality>

  <contact>
    <exclude body1="gripper" body2="handover_cylinder"/>
    <exclude body1="finger_left" body2="handover_cylinder"/>
    <exclude body1="finger_right" body2="handover_cylinder"/>
  </contact>

  <!-- home: robot as in models/clever.xml (fingers closed onto the payload's faces); payload at the TCP.
       qpos: base_free(7) wheels(2) j1..j7 fingers(2) pan tilt, handover_cylinder_free(7) -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001592602 0.9999999958 0.0000000001 0.0000917142 0
               0 0
               0 0.4500000004 -0.0000000001 1.6500000009 -0.0000000004 -0.5292036976 -0.0000000014
               0.02 0.02
               0 0.38
               0.8539607 -0.0000015364 0.955198659 0.7069375291 -0.0000196031 0.7072759874 0.0000848131"
         ctrl="0 0  0 0.45 0 1.65 0 -0.5292037 0  0.02  0 0.38"/>
  </keyframe>
</mujoco>
