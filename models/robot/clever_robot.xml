<!--
  Clever: differential-drive platform, 7-DOF modular arm (Amtec PowerCube-like), wrist F/T sensor,
  parallel-jaw gripper with finger force sensors, Sick-like 2D laser, pan/tilt stereo head.
  Paper: /work/shared/seed/000_3f61172790288d3f.txt, section 2, Figures 2 and 3.

  This file is meant to be <include>d by a model that supplies <option>, a floor and a keyframe
  (models/clever.xml, models/scenes/*.xml). It has no keyframe on purpose: MuJoCo rejects an included
  keyframe whose qpos size differs from the final model's.

  Conventions (see models/README.md for the full name contract):
  - Units SI, angles in radians (compiler angle="radian" below; a including file must not change it).
  - Body `base` origin = platform reference point P: midway between the drive wheels, at floor height,
    x forward, z up. qpos layout: base_free(7) wheels(2) arm_j1..7(7) fingers(2) pan, tilt(2) = 20.
  - All robot geoms are in geom group 2 (a laser/scanner ray cast skips them with geomgroup[2] = 0).
  - Arm zero configuration: arm straight up, all link frames parallel to `base`.
  - Contact bits: 1 = static furniture (tables, containers), 2 = robot platform (chassis, wheels,
    casters, laser, mast, head), 4 = free objects, 8 = building (floor, walls, pillars), 32 = arm
    (links, F/T sensor, gripper, fingers). Platform geoms: contype 2, conaffinity 45 (furniture, objects,
    building, arm). Arm geoms: contype 32, conaffinity 13 (furniture, objects, building): the arm touches
    the platform, mast, head and floor, but not itself (32 & 13 = 0; no arm self-collision is modelled)
    and the platform not itself (2 & 45 = 0). MuJoCo's parent-child filter keeps arm_link1 off the
    chassis it is mounted on. (Bit 16 is left free: tests/sim/calibration_skill_sim_test.cc uses it.)
    Geoms written by others with MuJoCo defaults (contype 1, conaffinity 1) touch every robot geom.
  - Masses are per geom; MuJoCo computes each body's inertia from the geom shapes, so inertias are
    consistent with the drawn primitives by construction.
-->
<mujoco model="clever_robot">
  <compiler angle="radian" inertiafromgeom="true"/>

  <default>
    <default class="clever">
      <geom group="2" contype="2" conaffinity="45" condim="3" friction="1 0.005 0.0001"/>
      <joint limited="true" damping="0" armature="0"/>
      <site group="2" size="0.01" rgba="1 0.2 0.2 1"/>
      <!-- Non-colliding geoms (covers, cameras, decoration); they keep their mass when one is given. -->
      <default class="clever_visual">
        <geom contype="0" conaffinity="0" mass="0"/>
      </default>
      <!-- Free casters: frictionless. priority 1 makes this geom's condim/friction/solref win over the
           floor's (condim="1" alone lost to the floor's parameters, see MUJOCO_NOTES.md). Sprung: their
           contacts are softer (time constant 0.05 s against the default 0.02 s), as a caster on a spring
           is, so the drive wheels carry most of the weight (models/README.md, "Support"). -->
      <default class="clever_caster">
        <geom type="sphere" size="0.04" priority="1" condim="1" friction="0 0 0" solref="0.05 1" mass="0.5"
              material="clever_caster"/>
      </default>
      <default class="clever_wheel">
        <geom type="cylinder" size="0.1 0.025" euler="1.5707963 0 0" mass="2.5" condim="3"
              friction="1 0.005 0.0001" material="clever_tyre"/>
        <!-- armature: reflected rotor inertia of a geared drive, about 1e-4 kg m^2 x (ratio ~30)^2. -->
        <joint type="hinge" axis="0 1 0" limited="false" damping="0.5" armature="0.1"/>
      </default>
      <!-- Arm modules: housings and link tubes. Stiff position servos need large armature (reflected rotor
           inertia of the geared modules) and joint damping (integrated implicitly by the Euler integrator). -->
      <default class="clever_arm">
        <geom material="clever_module" contype="32" conaffinity="13"/>
        <joint type="hinge"/>
        <default class="clever_tube">
          <geom type="cylinder" material="clever_tube"/>
        </default>
      </default>
      <!-- Finger pads: friction 1 and condim 4 (torsional friction resists the held object turning);
           priority 1 so these parameters win against the object's. MuJoCo's soft friction lets a held object
           creep; measured with a 10 kg box held at 150 N per finger (tests/sim/model_test.cc): default-like
           solimp 0.99/0.995 crept 0.54 mm/s, solimp 0.998/0.999 with solref 0.004 creeps about 0.12 mm/s.
           (solref 0.002 would halve it again but sits at MuJoCo's 2-timestep floor at dt = 1 ms.) -->
      <default class="clever_pad">
        <geom type="box" contype="32" conaffinity="13" priority="1" condim="4" friction="1 0.01 0.0001" solref="0.004 1"
              solimp="0.998 0.999 0.001" material="clever_pad"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="clever_chassis" rgba="0.18 0.30 0.55 1"/>
    <material name="clever_cover" rgba="0.85 0.86 0.88 1"/>
    <material name="clever_battery" rgba="0.25 0.25 0.25 1"/>
    <material name="clever_tyre" rgba="0.08 0.08 0.08 1"/>
    <material name="clever_hub" rgba="0.7 0.7 0.72 1"/>
    <material name="clever_caster" rgba="0.5 0.5 0.5 1"/>
    <material name="clever_laser" rgba="0.95 0.75 0.10 1"/>
    <material name="clever_module" rgba="0.62 0.66 0.72 1"/>
    <material name="clever_tube" rgba="0.85 0.85 0.87 1"/>
    <material name="clever_ft" rgba="0.15 0.15 0.15 1"/>
    <material name="clever_gripper" rgba="0.95 0.45 0.05 1"/>
    <material name="clever_pad" rgba="0.12 0.12 0.12 1"/>
    <material name="clever_mast" rgba="0.35 0.35 0.38 1"/>
    <material name="clever_camera" rgba="0.05 0.05 0.05 1"/>
  </asset>

  <worldbody>
    <!-- Standing pose: wheel and caster geoms touch z = 0 when base z = 0. -->
    <body name="base" childclass="clever" pos="0 0 0">
      <freejoint name="base_free"/>
      <site name="base_ref" pos="0 0 0" size="0.02"/>

      <!-- Chassis 0.90 m long, 0.52 m wide (0.63 m over the wheels), 0.44 m high, 8 cm ground clearance.
           Frame, covers, drives and electronics 75 kg; lead-acid batteries 50 kg low in the chassis. -->
      <geom name="chassis" type="box" size="0.45 0.26 0.22" pos="0 0 0.30" mass="75" material="clever_chassis"/>
      <geom name="battery" class="clever_visual" type="box" size="0.25 0.18 0.06" pos="-0.05 0 0.15" mass="50"
            material="clever_battery"/>
      <geom name="top_cover" class="clever_visual" type="box" size="0.44 0.255 0.005" pos="0 0 0.523"
            material="clever_cover"/>

      <!-- Four frictionless ball casters, 4 cm radius, near the chassis corners. -->
      <geom name="caster_front_left" class="clever_caster" pos="0.36 0.18 0.04"/>
      <geom name="caster_front_right" class="clever_caster" pos="0.36 -0.18 0.04"/>
      <geom name="caster_rear_left" class="clever_caster" pos="-0.36 0.18 0.04"/>
      <geom name="caster_rear_right" class="clever_caster" pos="-0.36 -0.18 0.04"/>

      <!-- Drive wheels, radius 0.10 m, track 0.58 m, axle at x = 0 (middle of the platform, Figure 3).
           Body origin on the wheel axis; +rotation about +y rolls the robot towards +x. -->
      <body name="wheel_left" pos="0 0.29 0.10">
        <joint name="wheel_left_joint" class="clever_wheel"/>
        <geom name="wheel_left_geom" class="clever_wheel"/>
        <geom name="wheel_left_hub" class="clever_visual" type="cylinder" size="0.05 0.027" euler="1.5707963 0 0"
              material="clever_hub"/>
      </body>
      <body name="wheel_right" pos="0 -0.29 0.10">
        <joint name="wheel_right_joint" class="clever_wheel"/>
        <geom name="wheel_right_geom" class="clever_wheel"/>
        <geom name="wheel_right_hub" class="clever_visual" type="cylinder" size="0.05 0.027" euler="1.5707963 0 0"
              material="clever_hub"/>
      </body>

      <!-- Sick LMS200-like laser (about 155 x 156 x 210 mm, 4.5 kg) on the front face, scan plane 0.30 m above
           the floor. Site x forward; scans are ray casts from the site in code. -->
      <geom name="laser_body" type="box" size="0.05 0.078 0.09" pos="0.50 0 0.27" mass="4.5" material="clever_laser"/>
      <site name="laser" pos="0.555 0 0.30" size="0.015"/>

      <!-- 7-DOF arm on the chassis top, 0.12 m ahead of P. Joint axes alternate z/y/z/y/z/y/z.
           Lengths: j1 base to j2 0.26 m, j2 to j4 0.38 m, j4 to j6 0.34 m, j6 to F/T face 0.12 m,
           F/T face to TCP 0.155 m: shoulder (j2) to TCP fully stretched 0.995 m.
           Housings sized like PowerCube PR110 (110 mm), PR090 (90 mm), PR070 (70 mm) modules. Link masses
           (arm_linkN = what joint N moves) from the PowerCube-based Schunk LWA's published description,
           ipa320/schunk_modular_robotics schunk_description/urdf/lwa/lwa.urdf.xacro (commit 04e226c1):
           5.99 / 5.73 / 4.21 / 3.67 / 2.31 / 2.06 / 1.12 kg, 25.1 kg in all, each link's geoms scaled to
           its figure. The file's inertias are placeholders (0.01-0.03 kg m^2 diagonal, at the link origin),
           so inertias stay computed from the geoms' shapes. Rated torques: see the actuators. -->
      <body name="arm_link1" childclass="clever_arm" pos="0.12 0 0.525">
        <!-- j1: PR110-class rotary module on the platform. -->
        <joint name="arm_j1" axis="0 0 1" range="-2.9 2.9" damping="600" armature="1.0"/>
        <geom name="arm_link1_flange" class="clever_tube" size="0.075 0.01" pos="0 0 0.01" mass="0.45"/>
        <geom name="arm_link1_module" type="box" size="0.055 0.055 0.055" pos="0 0 0.075" mass="4.49"/>
        <geom name="arm_link1_adapter" class="clever_tube" size="0.045 0.0375" pos="0 0 0.1675" mass="1.05"/>
        <body name="arm_link2" pos="0 0 0.26">
          <!-- j2 shoulder pitch: PR110-class module, upper arm tube 80 mm. -->
          <joint name="arm_j2" axis="0 1 0" range="-2.0 2.0" damping="600" armature="1.0"/>
          <geom name="arm_link2_module" type="box" size="0.055 0.055 0.055" mass="4.59"/>
          <geom name="arm_link2_tube" class="clever_tube" size="0.04 0.0625" pos="0 0 0.1175" mass="1.14"/>
          <body name="arm_link3" pos="0 0 0.18">
            <!-- j3 upper-arm roll: PR090-class module. -->
            <joint name="arm_j3" axis="0 0 1" range="-2.9 2.9" damping="250" armature="0.5"/>
            <geom name="arm_link3_module" type="box" size="0.045 0.045 0.045" pos="0 0 0.045" mass="3.51"/>
            <geom name="arm_link3_tube" class="clever_tube" size="0.035 0.0325" pos="0 0 0.1225" mass="0.70"/>
            <body name="arm_link4" pos="0 0 0.20">
              <!-- j4 elbow pitch: PR090-class module. -->
              <joint name="arm_j4" axis="0 1 0" range="-2.4 2.4" damping="250" armature="0.5"/>
              <geom name="arm_link4_module" type="box" size="0.045 0.045 0.045" mass="3.15"/>
              <geom name="arm_link4_tube" class="clever_tube" size="0.035 0.0275" pos="0 0 0.0725" mass="0.52"/>
              <body name="arm_link5" pos="0 0 0.10">
                <!-- j5 forearm roll: PR070-class module, forearm tube 60 mm. -->
                <joint name="arm_j5" axis="0 0 1" range="-2.9 2.9" damping="80" armature="0.2"/>
                <geom name="arm_link5_module" type="box" size="0.035 0.035 0.035" pos="0 0 0.035" mass="1.85"/>
                <geom name="arm_link5_tube" class="clever_tube" size="0.03 0.0675" pos="0 0 0.1375" mass="0.46"/>
                <body name="arm_link6" pos="0 0 0.24">
                  <!-- j6 wrist pitch: PR070-class module. -->
                  <joint name="arm_j6" axis="0 1 0" range="-2.0 2.0" damping="80" armature="0.2"/>
                  <geom name="arm_link6_module" type="box" size="0.035 0.035 0.035" mass="1.90"/>
                  <geom name="arm_link6_adapter" class="clever_tube" size="0.03 0.0125" pos="0 0 0.0475" mass="0.16"/>
                  <body name="arm_link7" pos="0 0 0.06">
                    <!-- j7 wrist roll: PR070-class module, plus the tool-side half of the F/T sensor
                         (ATI/JR3-class, about 80 mm diameter, 0.3 kg proximal of the measuring element). -->
                    <joint name="arm_j7" axis="0 0 1" range="-3.0 3.0" damping="30" armature="0.1"/>
                    <geom name="arm_link7_module" type="cylinder" size="0.035 0.015" pos="0 0 0.015" mass="0.82"/>
                    <geom name="ft_sensor_body" type="cylinder" size="0.04 0.015" pos="0 0 0.045" mass="0.3"
                          material="clever_ft"/>
                    <!-- Everything distal of the F/T measuring element: 0.9 kg housing + 2 x 0.15 kg fingers. -->
                    <body name="gripper" childclass="clever_arm" pos="0 0 0.06">
                      <!-- Mounting face = sensor frame S. At home: x along the approach direction, z up. -->
                      <site name="ft_site" pos="0 0 0" xyaxes="0 0 1 0 1 0" size="0.012"/>
                      <geom name="gripper_flange" type="cylinder" size="0.04 0.005" pos="0 0 0.005" mass="0.1"
                            material="clever_ft"/>
                      <geom name="gripper_housing" type="box" size="0.035 0.055 0.04" pos="0 0 0.05" mass="0.8"
                            material="clever_gripper"/>
                      <!-- Fingers: inner pad face at y = +q (left) / -q (right); 0 = closed, 0.05 = open. -->
                      <body name="finger_left" pos="0 0 0.09">
                        <joint name="finger_left_joint" type="slide" axis="0 1 0" range="0 0.05" damping="400"
                               armature="0.3"/>
                        <geom name="finger_left_geom" class="clever_pad" size="0.012 0.006 0.045"
                              pos="0 0.006 0.045" mass="0.15"/>
                        <site name="finger_left_pad" type="box" size="0.013 0.008 0.046" pos="0 0.006 0.045"
                              rgba="0.2 0.9 0.2 0.3"/>
                      </body>
                      <body name="finger_right" pos="0 0 0.09">
                        <joint name="finger_right_joint" type="slide" axis="0 -1 0" range="0 0.05" damping="400"
                               armature="0.3"/>
                        <geom name="finger_right_geom" class="clever_pad" size="0.012 0.006 0.045"
                              pos="0 -0.006 0.045" mass="0.15"/>
                        <site name="finger_right_pad" type="box" size="0.013 0.008 0.046" pos="0 -0.006 0.045"
                              rgba="0.2 0.9 0.2 0.3"/>
                      </body>
                      <!-- Tool centre point between the finger tips (tips at 0.18 m), axes as ft_site. -->
                      <site name="tcp" pos="0 0 0.155" xyaxes="0 0 1 0 1 0" size="0.012" rgba="0.1 0.6 1 1"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- Mast at the rear carrying the pan/tilt unit; camera height about 1.57 m, so that at home (tilt 0.38 rad
           down, towards a 0.75 m table 1.6 m ahead) the elbow stays in the lower part of the image. -->
      <geom name="mast" type="cylinder" size="0.03 0.465" pos="-0.33 0 0.985" mass="3.0" material="clever_mast"/>
      <body name="pan_link" pos="-0.33 0 1.47">
        <!-- Pan/tilt unit (PTU-46 class): about 0.6 kg pan stage, 1 kg tilt stage with stereo cameras. -->
        <joint name="pan" type="hinge" axis="0 0 1" range="-2.7 2.7" damping="1" armature="0.02"/>
        <geom name="pan_geom" type="box" size="0.04 0.04 0.02" mass="0.6" material="clever_mast"/>
        <body name="tilt_link" pos="0 0 0.06">
          <joint name="tilt" type="hinge" axis="0 1 0" range="-0.8 0.8" damping="1" armature="0.02"/>
          <geom name="tilt_bar" type="box" size="0.025 0.10 0.015" mass="0.6" material="clever_mast"/>
          <geom name="cam_left_body" type="box" size="0.035 0.022 0.022" pos="0.02 0.06 0.035" mass="0.2"
                material="clever_camera"/>
          <geom name="cam_right_body" type="box" size="0.035 0.022 0.022" pos="0.02 -0.06 0.035" mass="0.2"
                material="clever_camera"/>
          <!-- MuJoCo cameras look along their -z with y up: image right = -y, image up = +z of the tilt body,
               so both look along the tilt body's +x. Baseline 0.12 m. -->
          <camera name="cam_left" pos="0.056 0.06 0.035" xyaxes="0 -1 0 0 0 1" fovy="45"/>
          <camera name="cam_right" pos="0.056 -0.06 0.035" xyaxes="0 -1 0 0 0 1" fovy="45"/>
          <!-- 3D scanner origin, x along the viewing direction (rays cast in code). -->
          <site name="scanner3d" pos="0.03 0 -0.005" size="0.012"/>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <!-- Parallel jaw: the right finger mirrors the left one (the PG 70's jaws are synchronised by its
         mechanism). Both fingers are driven through the tendon `gripper_jaws` below, so in free motion this
         equality carries next to nothing; it centres the jaws on an object that one finger touches first.
         Its reaction is internal to the gripper body (both joints' parent). -->
    <joint name="finger_coupling" joint1="finger_right_joint" joint2="finger_left_joint" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
  </equality>

  <tendon>
    <!-- Mean opening of the two fingers: an actuator on it pushes both jaws alike (half its force each),
         so the jaws' reaction on the housing is symmetric and no sideways force reaches the F/T sensor. -->
    <fixed name="gripper_jaws">
      <joint joint="finger_left_joint" coef="0.5"/>
      <joint joint="finger_right_joint" coef="0.5"/>
    </fixed>
  </tendon>

  <contact>
    <exclude body1="finger_left" body2="finger_right"/>
  </contact>

  <actuator>
    <!-- Wheel velocity servos, ctrl in rad/s. 12 rad/s x 0.10 m = 1.2 m/s. kv dt / I = 60 x 0.001 / 0.1125
         = 0.53 (I = armature 0.1 + wheel 0.0125 kg m^2), inside the explicit-Euler stability bound (2).
         kv = 20 let the operator's push (40 N at the TCP, about 34 N m about the platform's vertical axis)
         turn the platform 4.7 mrad more than commanded in one 0.25 s control period, which moved the tool
         5 mm from where guidance put it (guidance_lead_10kg.yaml); 60 keeps it below 2.5 mm. -->
    <velocity name="wheel_left_vel" joint="wheel_left_joint" kv="60" ctrllimited="true" ctrlrange="-12 12"
              forcelimited="true" forcerange="-30 30"/>
    <velocity name="wheel_right_vel" joint="wheel_right_joint" kv="60" ctrllimited="true" ctrlrange="-12 12"
              forcelimited="true" forcerange="-30 30"/>
    <!-- Arm position servos, ctrl = goal joint angle (rad). Gravity is fed forward by the adapter
         (qfrc_applied = qfrc_bias on arm dofs), so kp sets the stiffness against external loads:
         a 50 N TCP push deflects the TCP by about 1 mm at home. forcerange = each module's rated torque,
         from the Schunk LWA description cited above (joint `limit effort`): 370 / 370 / 176 / 176 / 41.6 /
         20.1 / 9.6 N m. MuJoCo clamps only the actuator's own force to it; the adapter clamps the total
         (servo + its feed-forward through qfrc_applied) to the same figure (src/sim/clever_sim.cc). -->
    <position name="arm_a1" joint="arm_j1" kp="100000" ctrllimited="true" ctrlrange="-2.9 2.9"
              forcelimited="true" forcerange="-370 370"/>
    <position name="arm_a2" joint="arm_j2" kp="100000" ctrllimited="true" ctrlrange="-2.0 2.0"
              forcelimited="true" forcerange="-370 370"/>
    <position name="arm_a3" joint="arm_j3" kp="40000" ctrllimited="true" ctrlrange="-2.9 2.9"
              forcelimited="true" forcerange="-176 176"/>
    <position name="arm_a4" joint="arm_j4" kp="40000" ctrllimited="true" ctrlrange="-2.4 2.4"
              forcelimited="true" forcerange="-176 176"/>
    <position name="arm_a5" joint="arm_j5" kp="15000" ctrllimited="true" ctrlrange="-2.9 2.9"
              forcelimited="true" forcerange="-41.6 41.6"/>
    <position name="arm_a6" joint="arm_j6" kp="15000" ctrllimited="true" ctrlrange="-2.0 2.0"
              forcelimited="true" forcerange="-20.1 20.1"/>
    <position name="arm_a7" joint="arm_j7" kp="5000" ctrllimited="true" ctrlrange="-3.0 3.0"
              forcelimited="true" forcerange="-9.6 9.6"/>
    <!-- Gripper (Schunk PG 70-like, models/README.md "Gripper"): ctrl = per-finger opening (m), the goal
         of a position servo on the mean opening of both jaws. The adapter moves the goal at the PG 70's rated
         jaw speed and acceleration (CleverSim::kJawSpeed_mps); closing on an object the goal runs ahead of
         the stopped jaws and the force saturates at the gripping force, 200 N (Schunk's figure: the sum of
         both jaws' forces), i.e. 100 N per finger. kp 1e5 N/m saturates 2 mm ahead of the jaws; with the
         joint damping (400 N s/m per finger, 800 on the mean) the servo is about critically damped
         (mean-opening inertia 0.9 kg: 2 sqrt(1e5 x 0.9) = 600 N s/m). -->
    <position name="gripper_act" tendon="gripper_jaws" kp="100000" ctrllimited="true" ctrlrange="0 0.05"
              forcelimited="true" forcerange="-200 200"/>
    <position name="pan_act" joint="pan" kp="30" ctrllimited="true" ctrlrange="-2.7 2.7"
              forcelimited="true" forcerange="-5 5"/>
    <position name="tilt_act" joint="tilt" kp="30" ctrllimited="true" ctrlrange="-0.8 0.8"
              forcelimited="true" forcerange="-5 5"/>
  </actuator>

  <!-- The arm modules' viscous friction (N m s/rad per joint): the joint `dynamics damping` of the Schunk
       LWA description (ipa320/schunk_modular_robotics, schunk_description/urdf/lwa/lwa.urdf.xacro: 10 for
       joints 1-2, 5 for joints 3-7). The joint damping above is larger: the rest is the position servo's
       derivative term, which the motor supplies and which therefore counts against the rated torque
       (CleverSim::ClampArmTorques). -->
  <custom>
    <numeric name="arm_viscous_friction_Nms_per_rad" data="10 10 5 5 5 5 5"/>
  </custom>

  <sensor>
    <jointpos name="wheel_left_pos" joint="wheel_left_joint"/>
    <jointpos name="wheel_right_pos" joint="wheel_right_joint"/>
    <!-- Wrench of arm_link7 on the gripper subtree, in ft_site's frame; torque about ft_site. -->
    <force name="ft_force" site="ft_site"/>
    <torque name="ft_torque" site="ft_site"/>
    <!-- Sum of normal contact forces inside each pad site (N). -->
    <touch name="finger_left_force" site="finger_left_pad"/>
    <touch name="finger_right_force" site="finger_right_pad"/>
  </sensor>
</mujoco>
