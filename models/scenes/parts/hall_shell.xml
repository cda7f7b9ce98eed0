<!--
  Factory hall shell: concrete floor 20 m x 12 m (x from -8 to 12 m, y from -6 to 6 m), 4 m walls,
  six pillars, lights. Static geoms only, geom group 0, contact bit 8 "building" (contype 8,
  conaffinity 0: static geoms never need to touch each other; the robot and free objects select them by
  their conaffinity, see robot/clever_robot.xml).
  Walls: a drawn 0.2 m box (no contacts; laser rays hit it) plus an invisible collision plane on its inner
  face. A 20 m box has a 10 m bounding sphere, so every robot geom would run box-box or general convex
  collision against it every step (measured: about 35% slower stepping); plane collisions are analytic
  and cheap, and an infinite plane on the hall boundary is the same obstacle from the inside.
  Include from a model in models/scenes/ as "parts/hall_shell.xml" (MuJoCo 2.2 resolves include paths
  against the main file's directory). This part includes nothing itself.
-->
<mujoco>
  <default>
    <default class="hall_static">
      <geom group="0" contype="8" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
      <default class="hall_wall_visual">
        <geom type="box" contype="0" conaffinity="0" material="hall_wall"/>
      </default>
      <default class="hall_wall_plane">
        <geom type="plane" rgba="0 0 0 0"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="hall_floor_tex" type="2d" builtin="checker" rgb1="0.52 0.52 0.50" rgb2="0.46 0.46 0.45"
             width="512" height="512" mark="edge" markrgb="0.35 0.35 0.35"/>
    <material name="hall_floor" texture="hall_floor_tex" texrepeat="20 12" reflectance="0.03"/>
    <material name="hall_wall" rgba="0.82 0.80 0.74 1"/>
    <material name="hall_pillar" rgba="0.75 0.55 0.20 1"/>
  </asset>

  <worldbody>
    <light name="hall_light_1" pos="0 -2 3.8" dir="0 0 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <light name="hall_light_2" pos="4 2 3.8" dir="0 0 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <light name="hall_sun" directional="true" pos="2 0 5" dir="0.3 0.2 -1" diffuse="0.5 0.5 0.5" castshadow="true"/>

    <geom name="floor" class="hall_static" type="plane" pos="2 0 0" size="10 6 0.1" material="hall_floor"/>

    <!-- Walls: 0.2 m thick, 4 m high, inner faces on the hall boundary. -->
    <geom name="wall_north" class="hall_wall_visual" pos="2 6.1 2" size="10.2 0.1 2"/>
    <geom name="wall_south" class="hall_wall_visual" pos="2 -6.1 2" size="10.2 0.1 2"/>
    <geom name="wall_east" class="hall_wall_visual" pos="12.1 0 2" size="0.1 6 2"/>
    <geom name="wall_west" class="hall_wall_visual" pos="-8.1 0 2" size="0.1 6 2"/>
    <geom name="wall_north_plane" class="hall_wall_plane" pos="2 6 2" zaxis="0 -1 0" size="10 2 0.1"/>
    <geom name="wall_south_plane" class="hall_wall_plane" pos="2 -6 2" zaxis="0 1 0" size="10 2 0.1"/>
    <geom name="wall_east_plane" class="hall_wall_plane" pos="12 0 2" zaxis="-1 0 0" size="2 6 0.1"/>
    <geom name="wall_west_plane" class="hall_wall_plane" pos="-8 0 2" zaxis="1 0 0" size="2 6 0.1"/>

    <!-- Pillars 0.4 m x 0.4 m, clear of the robot start (origin) and the workstation (x about 1.8 m). -->
    <geom name="pillar_1" class="hall_static" type="box" pos="-4 3.5 2" size="0.2 0.2 2" material="hall_pillar"/>
    <geom name="pillar_2" class="hall_static" type="box" pos="-4 -3.5 2" size="0.2 0.2 2" material="hall_pillar"/>
    <geom name="pillar_3" class="hall_static" type="box" pos="4 3.5 2" size="0.2 0.2 2" material="hall_pillar"/>
    <geom name="pillar_4" class="hall_static" type="box" pos="4 -3.5 2" size="0.2 0.2 2" material="hall_pillar"/>
    <geom name="pillar_5" class="hall_static" type="box" pos="8 3.5 2" size="0.2 0.2 2" material="hall_pillar"/>
    <geom name="pillar_6" class="hall_static" type="box" pos="8 -3.5 2" size="0.2 0.2 2" material="hall_pillar"/>
  </worldbody>
</mujoco>
