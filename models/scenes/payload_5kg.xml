<!--
  5 kg payload: a steel block with a dense insert, held at the TCP.
  Robot (../robot/clever_robot.xml, included relative to this file's directory as MuJoCo 2.2 resolves includes
  against the main model file) on a floor, with a 5.0 kg block held between the fingers.
  The payload is a free body held rigidly to the gripper by three equality connects with non-collinear anchors
  at and next to the TCP (payload frame = TCP position, gripper body axes: z = approach = S x, y = S y,
  x = -S z). Not a <weld>: in MuJoCo 2.2.2 a weld's constraint torque enters the F/T sensor wrong (about twice
  the payload's moment, measured; its force is right), while connect forces are read exactly. A connect holds
  the relative pose of the model's reference configuration qpos0 (arm straight up), so the body's pos/quat
  below is the TCP at qpos0; the keyframe puts it at the TCP at home. Contacts between the payload and the
  gripper and fingers are excluded; it touches everything else (contype 4, conaffinity 15, like free objects).
  The off-centre centre of gravity comes from a dense non-colliding insert geom: the robot file sets
  <compiler inertiafromgeom="true">, which makes MuJoCo ignore <inertial> elements in every including model.
  True mass and centre of gravity for tests: CleverSim::DistalMass("payload_5kg") (body_mass, body_ipos).
  qpos: robot (20, as models/clever.xml but fingers at 0.025 m on the payload's faces) + payload_5kg_free (7)
  = 27. The keyframe places the payload where the connects hold it at home (no start-up jump; checked by
  tests/sim/calibration_skill_sim_test.cc): the rest state `clever settle models/scenes/payload_5kg.xml
  --payload payload_5kg` prints.
-->
<mujoco model="payload_5kg">
  <option timestep="0.001"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.56 0.58" rgb2="0.45 0.46 0.48"
             width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10" reflectance="0.05"/>
    <material name="payload_mat" rgba="0.55 0.57 0.6 1"/>
    <material name="payload_insert_mat" rgba="0.25 0.25 0.28 1"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 5" dir="0.2 0.3 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="floor_mat" group="0" contype="8" conaffinity="0"/>
  </worldbody>

  <include file="../robot/clever_robot.xml"/>

  <worldbody>
    <!-- 160 x 50 x 100 mm block, 4.0 kg, 20 mm beyond the TCP, plus a 1.0 kg insert high, left and forward. -->
    <body name="payload_5kg" pos="0.12 0 1.78" quat="1 0 0 0">
      <freejoint name="payload_5kg_free"/>
      <geom name="payload_5kg_geom" type="box" size="0.08 0.025 0.05" pos="0 0 0.02" mass="4.0" contype="4"
            conaffinity="15" material="payload_mat"/>
      <geom name="payload_5kg_insert" type="box" size="0.02 0.015 0.02" pos="-0.05 0.006 0.045" mass="1.0" contype="0"
            conaffinity="0" material="payload_insert_mat"/>
    </body>
  </worldbody>

  <equality>
    <!-- Three point connects (anchors in the gripper frame) make a rigid hold. solref 0.004: stiff, and above
         MuJoCo's 2-timestep floor at 1 ms. -->
    <connect name="payload_5kg_hold_tcp" body1="gripper" body2="payload_5kg" anchor="0 0 0.155" solref="0.004 1"/>
    <connect name="payload_5kg_hold_y" body1="gripper" body2="payload_5kg" anchor="0 0.05 0.155" solref="0.004 1"/>
    <connect name="payload_5kg_hold_x" body1="gripper" body2="payload_5kg" anchor="0.05 0 0.155" solref="0.004 1"/>
  </equality>

  <contact>
    <exclude body1="gripper" body2="payload_5kg"/>
    <exclude body1="finger_left" body2="payload_5kg"/>
    <exclude body1="finger_right" body2="payload_5kg"/>
  </contact>

  <!-- home: robot as in models/clever.xml (fingers closed onto the payload's faces); payload at the TCP.
       qpos: base_free(7) wheels(2) j1..j7 fingers(2) pan tilt, payload_5kg_free(7) -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001622638 0.9999999887 -0.0000000366 0.000150116 -0.0000000004
               0 0
               0 0.4500000091 -0.0000000018 1.6500000228 -0.0000000097 -0.5292036392 -0.0000000336
               0.025 0.025
               0 0.38
               0.8540784196 -0.00000202 0.9550924418 0.7068090951 -0.0000514252 0.7074043262 0.0001400922"
         ctrl="0 0  0 0.45 0 1.65 0 -0.5292037 0  0.025  0 0.38"/>
  </keyframe>
</mujoco>
