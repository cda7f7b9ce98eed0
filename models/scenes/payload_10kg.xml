<!--
  10 kg payload: a steel block (as the 10 kg block of tests/sim/model_test.cc) with a dense insert.
  Robot (../robot/clever_robot.xml, included relative to this file's directory as MuJoCo 2.2 resolves includes
  against the main model file) on a floor, with a 10.0 kg block held between the fingers.
  The payload is a free body held rigidly to the gripper by three equality connects with non-collinear anchors
  at and next to the TCP (payload frame = TCP position, gripper body axes: z = approach = S x, y = S y,
  x = -S z). Not a <weld>: in MuJoCo 2.2.2 a weld's constraint torque enters the F/T sensor wrong (about twice
  the payload's moment, measured; its force is right), while connect forces are read exactly
  (tests/sim/weld_ft_test.cc keeps both facts as a regression test). The connects are the gripper's switched
  hold (CleverSim::SetGripperOpening): active from the start here, off when the gripper opens (the block falls). A connect holds
  the relative pose of the model's reference configuration qpos0 (arm straight up), so the body's pos/quat
  below is the TCP at qpos0; the keyframe puts it at the TCP at home (this scene's own, gripper pointing down). Contacts between the payload and the
  gripper and fingers are excluded; it touches everything else (contype 4, conaffinity 15, like free objects).
  The off-centre centre of gravity comes from a dense non-colliding insert geom: the robot file sets
  <compiler inertiafromgeom="true">, which makes MuJoCo ignore <inertial> elements in every including model.
  True mass and centre of gravity for tests: CleverSim::DistalMass("payload_10kg") (body_mass, body_ipos).
  qpos: robot (20, as models/clever.xml but fingers at 0.04 m on the payload's faces) + payload_10kg_free (7)
  = 27. The keyframe places the payload where the connects hold it at home (no start-up jump; checked by
  tests/sim/calibration_skill_sim_test.cc).
  The keyframe is the rest state of the robot held at its home (the gripper pointing down, see the keyframe)
  with the payload (servos with their gravity and load feed-forward, fingers at 0.04 m): the platform sunk
  0.17 mm and pitched 0.35 mrad on its wheels and sprung casters, the payload on its soft connects a few um
  off the anchors. Printed by `clever settle models/scenes/payload_10kg.xml --payload payload_10kg` (3 s
  held from the keyframe, CleverSim::Reset carrying the held block to the posture); started unsettled, the
  F/T sensor read 1.6 N and 0.61 N m off its rest value and rang for 0.1 s. tests/sim/start_at_rest_test.cc checks that the reading at t = 0 is the
  rest reading.
-->
<mujoco model="payload_10kg">
  <option timestep="0.001"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.56 0.58" rgb2="0.45 0.46 0.48"
             width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10" reflectance="0.05"/>
    <material name="payload_mat" rgba="0.45 0.47 0.52 1"/>
    <material name="payload_insert_mat" rgba="0.25 0.25 0.28 1"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 5" dir="0.2 0.3 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="floor_mat" group="0" contype="8" conaffinity="0"/>
  </worldbody>

  <include file="../robot/clever_robot.xml"/>

  <worldbody>
    <!-- 200 x 80 x 80 mm block, 8.0 kg, 20 mm beyond the TCP, plus a 2.0 kg insert low, right and forward. -->
    <body name="payload_10kg" pos="0.12 0 1.78" quat="1 0 0 0">
      <freejoint name="payload_10kg_free"/>
      <geom name="payload_10kg_geom" type="box" size="0.1 0.04 0.04" pos="0 0 0.02" mass="8.0" contype="4"
            conaffinity="15" material="payload_mat"/>
      <geom name="payload_10kg_insert" type="box" size="0.025 0.025 0.025" pos="0.06 -0.01 0.03" mass="2.0" contype="0"
            conaffinity="0" material="payload_insert_mat"/>
    </body>
  </worldbody>

  <equality>
    <!-- Three point connects (anchors in the gripper frame) make a rigid hold. solref 0.004: stiff, and above
         MuJoCo's 2-timestep floor at 1 ms. -->
    <connect name="payload_10kg_hold_tcp" body1="gripper" body2="payload_10kg" anchor="0 0 0.155" solref="0.004 1"/>
    <connect name="payload_10kg_hold_y" body1="gripper" body2="payload_10kg" anchor="0 0.05 0.155" solref="0.004 1"/>
    <connect name="payload_10kg_hold_x" body1="gripper" body2="payload_10kg" anchor="0.05 0 0.155" solref="0.004 1"/>
  </equality>

  <contact>
    <exclude body1="gripper" body2="payload_10kg"/>
    <exclude body1="finger_left" body2="payload_10kg"/>
    <exclude body1="finger_right" body2="payload_10kg"/>
  </contact>

  <!-- home: the gripper pointing down (j2 0.5, j4 1.4, j6 = pi - 0.5 - 1.4), fingers closed onto the payload's
       faces, payload at the TCP (0.624, 0, 0.733). Not clever.xml's home (gripper level, ahead): there the
       10 kg block's moment about j6 is about 30 N m against the module's rated 20.1 N m (tests/sim/
       arm_torque_limit_test.cc); pointing down it is 1.2 N m, and j2 / j4 carry 90 / 48 N m of their 370 / 176.
       qpos: base_free(7) wheels(2) j1..j7 fingers(2) pan tilt, payload_10kg_free(7) -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001660661 0.9999999847 0.0000001203 0.0001750853 -0.0000000001
               0 0
               0.0000000001 0.5000000101 -0.0000000082 1.4000000252 -0.000000043 1.241592721 0
               0.04 0.04
               0 0.38
               0.6241804889 -0.0000001846 0.7331490733 -0.0003795686 0.0000000014 0.9999998808 0.0003070814"
         ctrl="0 0  0 0.5 0 1.4 0 1.2415926536 0  0.04  0 0.38"/>
  </keyframe>
</mujoco>
