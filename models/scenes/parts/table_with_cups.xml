<!--
  Workstation (Figure 11 of the paper: a table with three cups, plus a workpiece and a container).
  Table 0.8 m (x) x 1.2 m (y), top surface 0.75 m high, front edge 1.4 m ahead of the world origin (robot start).
  World coordinates throughout: MuJoCo 2.2 allows free joints only on children of the world body, so the
  cups and the workpiece cannot be grouped under a movable frame.
  Contact bits (see robot/clever_robot.xml): furniture contype 1 / conaffinity 0; free objects contype 4 /
  conaffinity 15 (furniture, robot, objects, building). Cup walls are cylinders, which MuJoCo 2.2 collides
  with boxes by the general convex routine (one contact point): a cylinder standing on the table top would
  rock. So each cup stands on a thin box foot (box-box gives a full contact patch) and the wall cylinder
  and handle do not collide with furniture or floor (conaffinity 6), only with the robot and other objects.
  Include from a model in models/scenes/ as "parts/table_with_cups.xml". Self-contained: its own ws_*
  classes and materials, includes nothing.
-->
<mujoco>
  <default>
    <default class="ws_static">
      <geom group="0" contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
    </default>
    <default class="ws_object">
      <geom group="0" contype="4" conaffinity="15" condim="3" friction="0.8 0.005 0.0001"/>
      <default class="ws_cup_wall">
        <geom type="cylinder" size="0.04 0.05" pos="0 0 0.05" conaffinity="6" mass="0.27" material="ws_cup"/>
      </default>
      <default class="ws_cup_handle">
        <geom type="box" size="0.012 0.005 0.03" pos="0.052 0 0.055" conaffinity="6" mass="0.03" material="ws_cup"/>
      </default>
      <default class="ws_cup_foot">
        <geom type="box" size="0.028 0.028 0.003" pos="0 0 0.003" mass="0" material="ws_cup"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="ws_table" rgba="0.55 0.40 0.25 1"/>
    <material name="ws_leg" rgba="0.3 0.3 0.32 1"/>
    <material name="ws_cup" rgba="0.92 0.92 0.95 1"/>
    <material name="ws_workpiece" rgba="0.70 0.72 0.76 1"/>
    <material name="ws_container" rgba="0.15 0.35 0.70 1"/>
  </asset>

  <worldbody>
    <body name="table" pos="1.8 0 0">
      <geom name="table_top" class="ws_static" type="box" size="0.4 0.6 0.02" pos="0 0 0.73" material="ws_table"/>
      <geom name="table_leg_1" class="ws_static" type="box" size="0.025 0.025 0.355" pos="0.35 0.55 0.355"
            material="ws_leg"/>
      <geom name="table_leg_2" class="ws_static" type="box" size="0.025 0.025 0.355" pos="0.35 -0.55 0.355"
            material="ws_leg"/>
      <geom name="table_leg_3" class="ws_static" type="box" size="0.025 0.025 0.355" pos="-0.35 0.55 0.355"
            material="ws_leg"/>
      <geom name="table_leg_4" class="ws_static" type="box" size="0.025 0.025 0.355" pos="-0.35 -0.55 0.355"
            material="ws_leg"/>
    </body>

    <!-- Cups: 80 mm diameter, 100 mm high, 0.3 kg; body origin at the centre of the cup's bottom.
         Handles point different ways (yaw 90, 172, -29 deg) so that ICP has something to disambiguate. -->
    <body name="cup_1" pos="1.6 -0.3 0.75" quat="0.7071068 0 0 0.7071068">
      <freejoint name="cup_1_free"/>
      <geom name="cup_1_wall" class="ws_cup_wall"/>
      <geom name="cup_1_handle" class="ws_cup_handle"/>
      <geom name="cup_1_foot" class="ws_cup_foot"/>
    </body>
    <body name="cup_2" pos="1.6 0 0.75" quat="0.0707372 0 0 0.9974950">
      <freejoint name="cup_2_free"/>
      <geom name="cup_2_wall" class="ws_cup_wall"/>
      <geom name="cup_2_handle" class="ws_cup_handle"/>
      <geom name="cup_2_foot" class="ws_cup_foot"/>
    </body>
    <body name="cup_3" pos="1.6 0.3 0.75" quat="0.9689124 0 0 -0.2474040">
      <freejoint name="cup_3_free"/>
      <geom name="cup_3_wall" class="ws_cup_wall"/>
      <geom name="cup_3_handle" class="ws_cup_handle"/>
      <geom name="cup_3_foot" class="ws_cup_foot"/>
    </body>

    <!-- Workpiece: machined block 160 x 100 x 60 mm, 2.0 kg (about 2.6 kg if solid aluminium: pocketed).
         Body origin at its centre. -->
    <body name="workpiece" pos="1.95 -0.3 0.78">
      <freejoint name="workpiece_free"/>
      <geom name="workpiece_geom" class="ws_object" type="box" size="0.08 0.05 0.03" mass="2.0"
            material="ws_workpiece"/>
    </body>

    <!-- Container: open tote 300 x 240 x 120 mm (outside), static, on the table. -->
    <body name="container" pos="1.95 0.3 0.75">
      <geom name="container_bottom" class="ws_static" type="box" size="0.15 0.12 0.005" pos="0 0 0.005"
            material="ws_container"/>
      <geom name="container_wall_front" class="ws_static" type="box" size="0.005 0.12 0.06" pos="-0.145 0 0.06"
            material="ws_container"/>
      <geom name="container_wall_back" class="ws_static" type="box" size="0.005 0.12 0.06" pos="0.145 0 0.06"
            material="ws_container"/>
      <geom name="container_wall_left" class="ws_static" type="box" size="0.14 0.005 0.06" pos="0 0.115 0.06"
            material="ws_container"/>
      <geom name="container_wall_right" class="ws_static" type="box" size="0.14 0.005 0.06" pos="0 -0.115 0.06"
            material="ws_container"/>
    </body>
  </worldbody>
</mujoco>
