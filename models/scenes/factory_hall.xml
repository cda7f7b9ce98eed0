<!--
  Factory hall with a workstation 1.4-2.2 m in front of the robot start (world origin, facing +x).
  Pieces: parts/hall_shell.xml (floor, walls, pillars, lights), ../robot/clever_robot.xml,
  parts/table_with_cups.xml (table, cup_1..cup_3, workpiece, container). Include paths are relative to
  this file's directory (MuJoCo 2.2 resolves them against the main model file, nested includes too).
  Order of includes fixes the qpos layout: robot (20) first, then cup_1, cup_2, cup_3, workpiece (7 each).
-->
<mujoco model="factory_hall">
  <option timestep="0.001"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <include file="parts/hall_shell.xml"/>
  <include file="../robot/clever_robot.xml"/>
  <include file="parts/table_with_cups.xml"/>

  <worldbody>
    <!-- top: straight down over robot start and workstation, image up = +x (driving direction). -->
    <camera name="top" pos="1.0 0 3.6" xyaxes="0 -1 0 1 0 0" fovy="60"/>
    <!-- overview: from behind-left of the robot, looking at the workstation. -->
    <camera name="overview" pos="-2.2 -3.2 2.6" xyaxes="0.685 -0.728 0 0.287 0.270 0.919" fovy="50"/>
  </worldbody>

  <!-- home: robot as in models/clever.xml; objects placed, yaw only, then the whole scene's rest state
       (`clever settle models/scenes/factory_hall.xml`: the cups sit 0.2 mm into the table, tilted < 1.5 mrad). -->
  <keyframe>
    <key name="home"
         qpos="0 0 -0.0001588937 0.9999999964 0.0000000001 0.0000851406 0
               0 0
               0 0.45 0 1.65 0 -0.5292037 0
               0.025 0.025
               0 0.38
               1.6 -0.300000104 0.749784795 0.7071066059 -0.0004978209 0.0004978209 0.7071066059
               1.600000103 -0.0000000147 0.749784795 0.0707371815 -0.0007022615 0.0000498008 0.9974947396
               1.5999999094 0.300000052 0.749784795 0.9689121851 0.0001741786 0.0006821386 -0.2474038841
               1.95 -0.3 0.7797844892 1 0 0 0"
         ctrl="0 0  0 0.45 0 1.65 0 -0.5292037 0  0.025  0 0.38"/>
  </keyframe>
</mujoco>
