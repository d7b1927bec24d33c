<!--
  Planar six-legged insect of Beer & Gallagher (1992), section 5.

  Naming convention (the walker and leg tasks derive legs, sides, order and
  neighbours from these names, so an edited body needs no code change; a missing
  name is reported by the loader):
    body   torso            the body; its centre of mass is what static stability checks
    joint  torso_x          slide along +x (forward); optional: slide torso_y, hinge torso_yaw
    Each leg has a LABEL: side letter L or R + segment number counted from the front
    (L1, L2, L3, R1, R2, R3; any count per side):
    body   leg_LABEL        child of torso, placed at the hip
    joint  hip_LABEL        hinge about the vertical, limited range; axis -z on the left and
                            +z on the right so that a positive angle is a forward swing on both sides
    joint  stretch_LABEL    passive slide along the leg (lets a supporting leg stretch)
    body   foot_LABEL       child of leg_LABEL, at the leg's length
    site   foot_LABEL       the foot tip
    geom   foot_LABEL       recoloured by the task: dark = down, light = up
    motor  swing_LABEL      on hip_LABEL, ctrl = forward - backward output in [-1, 1]
    sensor angle_LABEL      jointpos of hip_LABEL (the leg-angle sensor)
    equality pin_LABEL      connect between foot_LABEL and the world, inactive in the file;
                            the task re-anchors and activates it while the foot is down
  Crossbody neighbours: same segment, other side. Intersegmental: same side, adjacent segments.

  Units and the paper's quantities (Beer's 1996 LeggedAgent constants as defaults):
    length: leg length 15 (foot body 15 from the hip); hips at x = +12.5 / 0 / -12.5, y = +-5.
    time: one mj_step = one CTRNN Euler step = 0.1 time units (option timestep; the task
      may override it, e.g. 0.05 for convergence checks).
    leg swing: foot mass 0.044 at radius 15 gives a leg inertia ~10 about the hip; motor gear 5
      makes ctrl 1 a peak angular acceleration of 0.5 (Beer's swing torque gain); hip damping 5
      gives a terminal swing speed of 1 rad per time unit (Beer's maximum angular velocity).
    range: hip range +-pi/6 (Beer's angle limits); in stance the task switches the limit off so a
      supporting leg can be dragged past it, and then zeroes its torque (force only inside range).
    stance: a pinned foot turns hip torque into a force on the body at the hip (torque / leg
      length); the forces sum on torso_x, whose damping 0.5 is the paper's velocity-decay term.
    falls: static stability is enforced by the task (body and stance legs frozen, velocity zero
      while the centre of mass is outside the support polygon), not by gravity or contacts,
      which are off: the model is planar.
  Task constants that belong to the body are custom numerics below:
    max_speed            speed of the fitness's ideal walker (Beer's maximum body velocity 6)
    foot_down_threshold  a foot is down while its foot neuron's output exceeds this (0.5)
-->
<mujoco model="insect">
  <compiler angle="radian"/>
  <option timestep="0.1" integrator="Euler" solver="Newton" gravity="0 0 0">
    <flag contact="disable"/>
  </option>
  <size njmax="60" nconmax="20" nstack="30000"/>
  <default>
    <!-- stiff pins: solref time constant 0.2 is MuJoCo's floor of 2 * timestep -->
    <equality solref="0.2 1" solimp="0.95 0.99 0.001"/>
  </default>
  <custom>
    <numeric name="max_speed" data="6"/>
    <numeric name="foot_down_threshold" data="0.5"/>
  </custom>
  <worldbody>
    <light pos="0 0 80" dir="0 0 -1"/>
    <geom name="ground" type="plane" size="400 60 0.1" pos="0 0 -2" rgba="0.85 0.85 0.85 1"/>
    <body name="torso">
      <joint name="torso_x" type="slide" axis="1 0 0" damping="0.5"/>
      <geom name="torso" type="box" size="15 5 1.5" mass="1" rgba="0.3 0.45 0.6 1"/>
      <body name="leg_L1" pos="12.5 5 0">
        <joint name="hip_L1" type="hinge" axis="0 0 -1" limited="true" range="-0.5235987756 0.5235987756" damping="5"/>
        <geom name="leg_L1" type="capsule" fromto="0 0 0 0 15 0" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_L1" pos="0 15 0">
          <joint name="stretch_L1" type="slide" axis="0 1 0" armature="0.01"/>
          <geom name="foot_L1" type="sphere" size="1" mass="0.044" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_L1" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_L2" pos="0 5 0">
        <joint name="hip_L2" type="hinge" axis="0 0 -1" limited="true" range="-0.5235987756 0.5235987756" damping="5"/>
        <geom name="leg_L2" type="capsule" fromto="0 0 0 0 15 0" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_L2" pos="0 15 0">
          <joint name="stretch_L2" type="slide" axis="0 1 0" armature="0.01"/>
          <geom name="foot_L2" type="sphere" size="1" mass="0.044" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_L2" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_L3" pos="-12.5 5 0">
        <joint name="hip_L3" type="hinge" axis="0 0 -1" limited="true" range="-0.5235987756 0.5235987756" damping="5"/>
        <geom name="leg_L3" type="capsule" fromto="0 0 0 0 15 0" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_L3" pos="0 15 0">
          <joint name="stretch_L3" type="slide" axis="0 1 0" armature="0.01"/>
          <geom name="foot_L3" type="sphere" size="1" mass="0.044" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_L3" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R1" pos="12.5 -5 0">
        <joint name="hip_R1" type="hinge" axis="0 0 1" limited="true" range="-0.5235987756 0.5235987756" damping="5"/>
        <geom name="leg_R1" type="capsule" fromto="0 0 0 0 -15 0" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_R1" pos="0 -15 0">
          <joint name="stretch_R1" type="slide" axis="0 -1 0" armature="0.01"/>
          <geom name="foot_R1" type="sphere" size="1" mass="0.044" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_R1" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R2" pos="0 -5 0">
        <joint name="hip_R2" type="hinge" axis="0 0 1" limited="true" range="-0.5235987756 0.5235987756" damping="5"/>
        <geom name="leg_R2" type="capsule" fromto="0 0 0 0 -15 0" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_R2" pos="0 -15 0">
          <joint name="stretch_R2" type="slide" axis="0 -1 0" armature="0.01"/>
          <geom name="foot_R2" type="sphere" size="1" mass="0.044" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_R2" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R3" pos="-12.5 -5 0">
        <joint name="hip_R3" type="hinge" axis="0 0 1" limited="true" range="-0.5235987756 0.5235987756" damping="5"/>
        <geom name="leg_R3" type="capsule" fromto="0 0 0 0 -15 0" size="0.4" mass="0.001" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_R3" pos="0 -15 0">
          <joint name="stretch_R3" type="slide" axis="0 -1 0" armature="0.01"/>
          <geom name="foot_R3" type="sphere" size="1" mass="0.044" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_R3" pos="0 0 0" size="0.5"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="swing_L1" joint="hip_L1" gear="5" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="swing_L2" joint="hip_L2" gear="5" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="swing_L3" joint="hip_L3" gear="5" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="swing_R1" joint="hip_R1" gear="5" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="swing_R2" joint="hip_R2" gear="5" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="swing_R3" joint="hip_R3" gear="5" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
  <sensor>
    <jointpos name="angle_L1" joint="hip_L1"/>
    <jointpos name="angle_L2" joint="hip_L2"/>
    <jointpos name="angle_L3" joint="hip_L3"/>
    <jointpos name="angle_R1" joint="hip_R1"/>
    <jointpos name="angle_R2" joint="hip_R2"/>
    <jointpos name="angle_R3" joint="hip_R3"/>
  </sensor>
  <equality>
    <connect name="pin_L1" body1="foot_L1" anchor="0 0 0" active="false"/>
    <connect name="pin_L2" body1="foot_L2" anchor="0 0 0" active="false"/>
    <connect name="pin_L3" body1="foot_L3" anchor="0 0 0" active="false"/>
    <connect name="pin_R1" body1="foot_R1" anchor="0 0 0" active="false"/>
    <connect name="pin_R2" body1="foot_R2" anchor="0 0 0" active="false"/>
    <connect name="pin_R3" body1="foot_R3" anchor="0 0 0" active="false"/>
  </equality>
</mujoco>
