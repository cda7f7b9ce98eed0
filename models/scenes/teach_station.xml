<!--
  Teaching station (paper section 5): a table right in front of the robot with three similar cups and a
  container, for teaching a fetch-and-place by compliant motion and replaying it where a cup stands now
  (scenarios/teach_cup.yaml, scenarios/replay_cup.yaml, docs/teaching.md).
  Robot at the world origin facing +x. Table 0.6 m (x) x 1.0 m (y), top 0.75 m high, x from 0.40 to 1.00 m:
  its top overhangs the chassis front (0.45 m, laser to 0.55 m, chassis top 0.52 m below the top's 0.73 m
  underside) and its legs stand beside the chassis (|y| = 0.475 m > 0.26 m), so the arm reaches cups from
  above (gripper pointing down) 0.45-0.75 m ahead of P. Driving in, the arm's shoulder (the j2 module)
  meets the table's near edge after 0.20 m (the mast, x = -0.33 m, only after 0.6 m): replay.max_drive_m
  0.18 in scenarios/replay_cup.yaml.
  Cups as parts/table_with_cups.xml (80 mm diameter, 100 mm high, 0.3 kg, body origin at the centre of the
  bottom, handle along the body's +x); here each has the gripper's switched hold (three connects, as
  grasp_workpiece.xml). Container: open tote 300 x 240 x 120 mm outside, static.
  qpos: robot (20) + cup_1, cup_2, cup_3, cup_large, workpiece free joints (7 each) = 55.
-->
<mujoco model="teach_station">
  <option timestep="0.001" noslip_iterations="4"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <default>
    <default class="ts_static">
      <geom group="0" contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
    </default>
    <default class="ts_object">
      <geom group="0" contype="4" conaffinity="15" condim="3" friction="0.8 0.005 0.0001"/>
      <default class="ts_cup_wall">
        <geom type="cylinder" size="0.04 0.05" pos="0 0 0.05" conaffinity="6" mass="0.27" material="ts_cup"/>
      </default>
      <default class="ts_cup_handle">
        <geom type="box" size="0.012 0.005 0.03" pos="0.052 0 0.055" conaffinity="6" mass="0.03" material="ts_cup"/>
      </default>
      <default class="ts_cup_foot">
        <geom type="box" size="0.028 0.028 0.003" pos="0 0 0.003" mass="0" material="ts_cup"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="ts_floor_tex" type="2d" builtin="checker" rgb1="0.52 0.52 0.50" rgb2="0.46 0.46 0.45"
             width="512" height="512"/>
    <material name="ts_floor" texture="ts_floor_tex" texrepeat="8 8" reflectance="0.03"/>
    <material name="ts_table" rgba="0.55 0.40 0.25 1"/>
    <material name="ts_leg" rgba="0.3 0.3 0.32 1"/>
    <material name="ts_cup" rgba="0.92 0.92 0.95 1"/>
    <material name="ts_container" rgba="0.15 0.35 0.70 1"/>
    <material name="ts_workpiece" rgba="0.70 0.72 0.76 1"/>
  </asset>

  <worldbody>
    <light name="ts_light" pos="0.5 -1 3" dir="0 0.3 -1" diffuse="0.6 0.6 0.6" castshadow="false"/>
    <light name="ts_sun" directional="true" pos="1 0 5" dir="0.3 0.2 -1" diffuse="0.5 0.5 0.5" castshadow="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="ts_floor" group="0" contype="8" conaffinity="0"/>
    <body name="table" pos="0.70 0 0">
      <geom name="table_top" class="ts_static" type="box" size="0.30 0.50 0.02" pos="0 0 0.73" material="ts_table"/>
      <geom name="table_leg_1" class="ts_static" type="box" size="0.025 0.025 0.355" pos="0.275 0.475 0.355"
            material="ts_leg"/>
      <geom name="table_leg_2" class="ts_static" type="box" size="0.025 0.025 0.355" pos="0.275 -0.475 0.355"
            material="ts_leg"/>
      <geom name="table_leg_3" class="ts_static" type="box" size="0.025 0.025 0.355" pos="-0.275 0.475 0.355"
            material="ts_leg"/>
      <geom name="table_leg_4" class="ts_static" type="box" size="0.025 0.025 0.355" pos="-0.275 -0.475 0.355"
            material="ts_leg"/>
    </body>
    <!-- Container: the tote's inside is x 0.415-0.705 m, y -0.415..-0.185 m, floor at 0.76 m. -->
    <body name="container" pos="0.56 -0.30 0.75">
      <geom name="container_bottom" class="ts_static" type="box" size="0.15 0.12 0.005" pos="0 0 0.005"
            material="ts_container"/>
      <geom name="container_wall_front" class="ts_static" type="box" size="0.005 0.12 0.06" pos="-0.145 0 0.06"
            material="ts_container"/>
      <geom name="container_wall_back" class="ts_static" type="box" size="0.005 0.12 0.06" pos="0.145 0 0.06"
            material="ts_container"/>
      <geom name="container_wall_left" class="ts_static" type="box" size="0.14 0.005 0.06" pos="0 0.115 0.06"
            material="ts_container"/>
      <geom name="container_wall_right" class="ts_static" type="box" size="0.14 0.005 0.06" pos="0 -0.115 0.06"
            material="ts_container"/>
    </body>
    <camera name="top" pos="0.4 0 3.2" xyaxes="0 -1 0 1 0 0" fovy="45"/>
    <camera name="overview" pos="-1.2 -1.9 1.9" xyaxes="0.85 -0.53 0 0.25 0.40 0.88" fovy="50"/>
  </worldbody>

  <include file="../robot/clever_robot.xml"/>

  <!-- After the robot, so that the robot keeps qpos 0-19. Handles: cup_2 (the taught one) toward the robot
       (yaw 180 deg, in the head scanner's view), cup_1 turned 150 deg, cup_3 turned -150 deg. -->
  <worldbody>
    <body name="cup_1" pos="0.62 0.34 0.75" quat="0.2588190 0 0 0.9659258">
      <freejoint name="cup_1_free"/>
      <geom name="cup_1_wall" class="ts_cup_wall"/>
      <geom name="cup_1_handle" class="ts_cup_handle"/>
      <geom name="cup_1_foot" class="ts_cup_foot"/>
    </body>
    <body name="cup_2" pos="0.60 0.08 0.75" quat="0 0 0 1">
      <freejoint name="cup_2_free"/>
      <geom name="cup_2_wall" class="ts_cup_wall"/>
      <geom name="cup_2_handle" class="ts_cup_handle"/>
      <geom name="cup_2_foot" class="ts_cup_foot"/>
    </body>
    <body name="cup_3" pos="0.72 -0.06 0.75" quat="0.2588190 0 0 -0.9659258">
      <freejoint name="cup_3_free"/>
      <geom name="cup_3_wall" class="ts_cup_wall"/>
      <geom name="cup_3_handle" class="ts_cup_handle"/>
      <geom name="cup_3_foot" class="ts_cup_foot"/>
    </body>
    <!-- Objects of other shapes, for recognition to reject (docs/teaching.md): a cup 1.5 times the size
         (120 mm diameter, 150 mm high, 0.6 kg) and the workpiece block of parts/table_with_cups.xml
         (160 x 100 x 60 mm, 2.0 kg), both beyond the arm's reach at the far edge of the table. -->
    <body name="cup_large" pos="0.92 -0.35 0.75" quat="0 0 0 1">
      <freejoint name="cup_large_free"/>
      <geom name="cup_large_wall" class="ts_object" type="cylinder" size="0.06 0.075" pos="0 0 0.075"
            conaffinity="6" mass="0.55" material="ts_cup"/>
      <geom name="cup_large_handle" class="ts_object" type="box" size="0.018 0.0075 0.045" pos="0.078 0 0.0825"
            conaffinity="6" mass="0.05" material="ts_cup"/>
      <geom name="cup_large_foot" class="ts_object" type="box" size="0.042 0.042 0.0045" pos="0 0 0.0045"
            mass="0" material="ts_cup"/>
    </body>
    <body name="workpiece" pos="0.92 0.43 0.78">
      <freejoint name="workpiece_free"/>
      <geom name="workpiece_geom" class="ts_object" type="box" size="0.08 0.05 0.03" mass="2.0"
            material="ts_workpiece"/>
    </body>
  </worldbody>

  <equality>
    <!-- The gripper's switched holds (CleverSim::SetGripperOpening), one per cup, off until the closed jaws
         press on that cup with 50 N per finger (three non-collinear connects each, as grasp_workpiece.xml). -->
    <connect name="cup_1_hold_tcp" body1="gripper" body2="cup_1" anchor="0 0 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_1_hold_y" body1="gripper" body2="cup_1" anchor="0 0.05 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_1_hold_x" body1="gripper" body2="cup_1" anchor="0.05 0 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_2_hold_tcp" body1="gripper" body2="cup_2" anchor="0 0 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_2_hold_y" body1="gripper" body2="cup_2" anchor="0 0.05 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_2_hold_x" body1="gripper" body2="cup_2" anchor="0.05 0 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_3_hold_tcp" body1="gripper" body2="cup_3" anchor="0 0 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_3_hold_y" body1="gripper" body2="cup_3" anchor="0 0.05 0.155" solref="0.004 1" active="false"/>
    <connect name="cup_3_hold_x" body1="gripper" body2="cup_3" anchor="0.05 0 0.155" solref="0.004 1" active="false"/>
  </equality>

  <!-- home: robot as in models/clever.xml; cups placed, then the scene's rest state
       (`clever settle models/scenes/teach_station.xml`: the cups sit 0.2 mm into the table). -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001588937 0.9999999964 0.0000000001 0.0000851406 0
               0 0
               0 0.45 0 1.65 0 -0.5292037 0
               0.025 0.025
               0 0.38
               0.6200000901 0.3399999480 0.7497847950 0.2588189455 -0.0006800360 0.0001822151 0.9659255964
               0.6000001052 0.0799999960 0.7497847950 -0.0000000981 -0.0007040251 -0.0000000001 0.9999997522
               0.7200000912 -0.0599999504 0.7497847950 0.2588189985 0.0006800360 0.0001822151 -0.9659255822
               0.92 -0.35 0.7497846997 0.0000000016 -0.0003893923 0.0000000000 0.9999999242
               0.92 0.43 0.7797844892 1 0 0 0"
         ctrl="0 0  0 0.45 0 1.65 0 -0.5292037 0  0.025  0 0.38"/>
  </keyframe>
</mujoco>
