<!--
  Physical 3-D six-legged insect: the planar insect of Beer & Gallagher (1992), section 5
  (mjcf/insect.xml), given a body that stands, slips and falls by physics. The "walker3d" task
  drives it with the planar walker's controller unchanged, so a planar genome walks it as it is.

  Naming convention (the walker3d task derives legs, sides, order and neighbours from these names,
  as the planar task does; a missing name is reported by the loader in one line):
    body   torso            the body, on a free joint
    joint  torso            its free joint
    geom   belly            the torso's box; it touching the floor is a fall
    Each leg has a LABEL: side letter L or R + segment number counted from the front
    (L1, L2, L3, R1, R2, R3; any count per side):
    body   leg_LABEL        child of torso, placed at the hip
    joint  hip_LABEL        hinge at the hip about the vertical, limited range (the paper's swing);
                            axis -z on the left and +z on the right, so that a positive angle is a
                            forward swing on both sides, as in the planar insect
    motor  swing_LABEL      on hip_LABEL, ctrl = forward - backward output in [-1, 1]
    body   foot_LABEL       child of leg_LABEL, at the leg's length
    joint  lift_LABEL       slide along +z in foot_LABEL: the foot's height
    position lift_LABEL     servo on lift_LABEL; the task sets its target to foot_down_target while
                            the foot neuron's output exceeds foot_down_threshold, else foot_up_target
    joint  stretch_LABEL    optional: passive slide along the leg, with a weak spring
    geom   foot_LABEL       sphere in foot_LABEL: the only leg geom that collides
    site   foot_LABEL       the foot's centre, for display
  Crossbody neighbours: same segment, other side. Intersegmental: same side, adjacent segments.

  Units as the planar insect: leg length 15 (foot body 15 from the hip), hips at
  x = +12.5 / 0 / -12.5, y = +-5, hip range +-pi/6, hip damping 5 and armature 10 and motor gear 5
  (the planar insect's swing: peak angular acceleration 0.5, terminal swing speed 1 rad per time
  unit), torso 30 x 10 x 3 of mass 1. The floor is the plane z = 0; only the feet and the belly
  collide with it (contype 2 against its conaffinity 2), friction 1.
    gravity 5 (length units per time unit squared). Real-insect gravity in these units is about
      98; under it the lift servos cannot hold the body up: a planar tripod genome spends 55% of
      its time on its belly and makes no headway (docs/TRANSFER.md). At 5 the body's weight
      (mass 1.31: torso 1, feet 0.05 each) is carried by the feet with each servo pressed by a
      fraction of a unit, and the planar insect's thrust of a few tenths per leg walks it. The
      walker3d task's task.gravity sets it (it replaces the value below).
    stance: a foot down presses on the floor like a spring: its servo's target foot_down_target
      lies 1 below the floor for a torso at the height it is built at; kp 10, so the torso rides
      about 5.8 above the floor on three feet and 6.1 on six. Its hip motor then pushes the body
      through the foot's friction, and the foot slips when the legs disagree.
    swing: a foot up is raised to foot_up_target, the hip's height, above the bottom of the belly,
      so a body on no feet comes down on its belly (a fall).
    stretch: a supporting leg's foot may slide radially (+-3) against a spring of 0.05 that
      brings it back in swing. A planar tripod genome walks 0.81 per time unit with it, 0.71
      with a spring of 0.5 and 0.31 without the slide (docs/TRANSFER.md).
    time: timestep 0.02; the task steps the network every 0.1 time units (task.control_step), five
      mj_steps with the feet and commands held.
  Task constants that belong to the body are custom numerics below:
    max_speed            the fitness's ideal speed (6, the planar insect's)
    foot_down_threshold  a foot is down while its foot neuron's output exceeds this (0.5)
    foot_down_target     the lift servo's target of a foot down (below the floor)
    foot_up_target       and of a foot up
-->
<mujoco model="insect3d">
  <compiler angle="radian"/>
  <option timestep="0.02" integrator="Euler" solver="Newton" iterations="20" tolerance="1e-6" gravity="0 0 -5"/>
  <size njmax="100" nconmax="20"/>
  <custom>
    <numeric name="max_speed" data="6"/>
    <numeric name="foot_down_threshold" data="0.5"/>
    <numeric name="foot_down_target" data="-5"/>
    <numeric name="foot_up_target" data="0"/>
  </custom>
  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="hip">
      <joint type="hinge" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
    </default>
    <default class="limb">
      <geom type="capsule" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
    </default>
    <default class="stretch">
      <joint type="slide" limited="true" range="-3 3" stiffness="0.05" damping="0.1" armature="0.01"/>
    </default>
    <default class="lift">
      <joint type="slide" axis="0 0 1" limited="true" range="-8 2" damping="1" armature="0.01"/>
      <position kp="10" ctrllimited="true" ctrlrange="-8 2"/>
    </default>
    <default class="foot">
      <geom type="sphere" size="1" mass="0.05" contype="2" friction="1 0.005 0.0001" rgba="0.95 0.9 0.6 1"/>
    </default>
    <default class="swing">
      <motor gear="5" ctrllimited="true" ctrlrange="-1 1"/>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 80" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="400 60 0.1" conaffinity="2" friction="1 0.005 0.0001" rgba="0.85 0.85 0.85 1"/>
    <body name="torso" pos="0 0 5">
      <joint name="torso" type="free" damping="0.1"/>
      <geom name="belly" type="box" size="15 5 1.5" mass="1" contype="2" rgba="0.3 0.45 0.6 1"/>
      <body name="leg_L1" pos="12.5 5 0">
        <joint name="hip_L1" class="hip" axis="0 0 -1"/>
        <geom name="leg_L1" class="limb" fromto="0 0 0 0 15 0"/>
        <body name="foot_L1" pos="0 15 0">
          <joint name="stretch_L1" class="stretch" axis="0 1 0"/>
          <joint name="lift_L1" class="lift"/>
          <geom name="foot_L1" class="foot"/>
          <site name="foot_L1" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_L2" pos="0 5 0">
        <joint name="hip_L2" class="hip" axis="0 0 -1"/>
        <geom name="leg_L2" class="limb" fromto="0 0 0 0 15 0"/>
        <body name="foot_L2" pos="0 15 0">
          <joint name="stretch_L2" class="stretch" axis="0 1 0"/>
          <joint name="lift_L2" class="lift"/>
          <geom name="foot_L2" class="foot"/>
          <site name="foot_L2" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_L3" pos="-12.5 5 0">
        <joint name="hip_L3" class="hip" axis="0 0 -1"/>
        <geom name="leg_L3" class="limb" fromto="0 0 0 0 15 0"/>
        <body name="foot_L3" pos="0 15 0">
          <joint name="stretch_L3" class="stretch" axis="0 1 0"/>
          <joint name="lift_L3" class="lift"/>
          <geom name="foot_L3" class="foot"/>
          <site name="foot_L3" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R1" pos="12.5 -5 0">
        <joint name="hip_R1" class="hip" axis="0 0 1"/>
        <geom name="leg_R1" class="limb" fromto="0 0 0 0 -15 0"/>
        <body name="foot_R1" pos="0 -15 0">
          <joint name="stretch_R1" class="stretch" axis="0 -1 0"/>
          <joint name="lift_R1" class="lift"/>
          <geom name="foot_R1" class="foot"/>
          <site name="foot_R1" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R2" pos="0 -5 0">
        <joint name="hip_R2" class="hip" axis="0 0 1"/>
        <geom name="leg_R2" class="limb" fromto="0 0 0 0 -15 0"/>
        <body name="foot_R2" pos="0 -15 0">
          <joint name="stretch_R2" class="stretch" axis="0 -1 0"/>
          <joint name="lift_R2" class="lift"/>
          <geom name="foot_R2" class="foot"/>
          <site name="foot_R2" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R3" pos="-12.5 -5 0">
        <joint name="hip_R3" class="hip" axis="0 0 1"/>
        <geom name="leg_R3" class="limb" fromto="0 0 0 0 -15 0"/>
        <body name="foot_R3" pos="0 -15 0">
          <joint name="stretch_R3" class="stretch" axis="0 -1 0"/>
          <joint name="lift_R3" class="lift"/>
          <geom name="foot_R3" class="foot"/>
          <site name="foot_R3" pos="0 0 0" size="0.5"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="swing_L1" joint="hip_L1" class="swing"/>
    <position name="lift_L1" joint="lift_L1" class="lift"/>
    <motor name="swing_L2" joint="hip_L2" class="swing"/>
    <position name="lift_L2" joint="lift_L2" class="lift"/>
    <motor name="swing_L3" joint="hip_L3" class="swing"/>
    <position name="lift_L3" joint="lift_L3" class="lift"/>
    <motor name="swing_R1" joint="hip_R1" class="swing"/>
    <position name="lift_R1" joint="lift_R1" class="lift"/>
    <motor name="swing_R2" joint="hip_R2" class="swing"/>
    <position name="lift_R2" joint="lift_R2" class="lift"/>
    <motor name="swing_R3" joint="hip_R3" class="swing"/>
    <position name="lift_R3" joint="lift_R3" class="lift"/>
  </actuator>
</mujoco>
