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
    joint  hip_LABEL        hinge at the hip about the vertical, limited range; axis -z on the left
                            and +z on the right so that a positive angle is a forward swing on both sides
    joint  stretch_LABEL    passive slide along the leg (lets a supporting leg stretch)
    body   foot_LABEL       child of leg_LABEL, at the leg's length
    site   foot_LABEL       the foot tip
    geom   foot_LABEL       drawn dark while the foot is down
    motor  swing_LABEL      on hip_LABEL, ctrl = forward - backward output in [-1, 1]
    sensor angle_LABEL      jointpos of hip_LABEL (the leg-angle sensor)
    equality pin_LABEL      connect between foot_LABEL (anchor 0 0 0) and the world, inactive in the
                            file; the task anchors and activates it while the foot is down (it records
                            the planted foot: the equality stage is off, see "stance" below)
  Crossbody neighbours: same segment, other side. Intersegmental: same side, adjacent segments.

  Units and the paper's quantities (Beer's 1996 LeggedAgent constants as defaults):
    length: leg length 15 (foot body 15 from the hip); hips at x = +12.5 / 0 / -12.5, y = +-5.
    time: one mj_step = one CTRNN Euler step = 0.1 time units (option timestep; the task
      may override it, e.g. 0.05 for convergence checks).
    swing ("any forces it generates serve only to swing that leg"): the leg's inertia about its
      hip is the hip's armature 10, joint-space inertia with no coupling to torso_x; the leg and
      foot geoms weigh 1e-6, so a swing pushes the body by less than a millionth of a stance leg's
      thrust. Motor gear 5 makes ctrl 1 a peak angular acceleration of 0.5 (Beer's swing torque
      gain); hip damping 5 gives a terminal swing speed of 1 rad per time unit (Beer's maximum
      angular velocity).
    range: hip range +-pi/6 (Beer's angle limits), a hard stop of the swing as in Beer's code
      (the task clamps the angle and stops the leg; MuJoCo's soft limit would let it overshoot).
      A supporting leg may be dragged past it, and then applies force only to push back into it.
    stance ("the forces exerted by each stancing leg are summed to produce a resultant force"):
      a leg whose foot is down follows its planted foot kinematically (angle and stretch) and its
      motor is idle; its command becomes a force on the body at the hip along +x of
      gear x ctrl / leg length = 1/3 at full command (angle-independent, as Beer's MaxLegForce x
      output). The forces sum on torso_x (mass 1).
    velocity decay: torso_x damping 0.1 (a coasting body loses 63% of its speed in 10 time units,
      about two steps of an evolved walker); the speed is capped at max_speed (Beer's maximum body
      velocity, the speed of the fitness's ideal walker), which a tripod at full thrust reaches.
    falls: static stability is enforced by the task, not by gravity or contacts, which are off: the
      model is planar. A body whose centre of mass is outside the support polygon when a step
      begins does not move (velocity zero); one whose centre of mass leaves the polygon during a
      step falls where it crosses the edge (the step is cut there, velocity zero), as it would in
      the paper's continuous time, rather than ending the step beyond it.
  Task constants that belong to the body are custom numerics below:
    max_speed            the body's speed limit along torso_x and the fitness's ideal speed (6)
    foot_down_threshold  a foot is down while its foot neuron's output exceeds this (0.5)
-->
<mujoco model="insect">
  <compiler angle="radian"/>
  <option timestep="0.1" integrator="Euler" solver="Newton" gravity="0 0 0">
    <flag contact="disable" equality="disable"/>
  </option>
  <size njmax="60" nconmax="20" nstack="30000"/>
  <custom>
    <numeric name="max_speed" data="6"/>
    <numeric name="foot_down_threshold" data="0.5"/>
  </custom>
  <worldbody>
    <light pos="0 0 80" dir="0 0 -1"/>
    <geom name="ground" type="plane" size="400 60 0.1" pos="0 0 -2" rgba="0.85 0.85 0.85 1"/>
    <body name="torso">
      <joint name="torso_x" type="slide" axis="1 0 0" damping="0.1"/>
      <geom name="torso" type="box" size="15 5 1.5" mass="1" rgba="0.3 0.45 0.6 1"/>
      <body name="leg_L1" pos="12.5 5 0">
        <joint name="hip_L1" type="hinge" axis="0 0 -1" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
        <geom name="leg_L1" type="capsule" fromto="0 0 0 0 15 0" size="0.4" mass="1e-6" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_L1" pos="0 15 0">
          <joint name="stretch_L1" type="slide" axis="0 1 0" armature="0.01"/>
          <geom name="foot_L1" type="sphere" size="1" mass="1e-6" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_L1" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_L2" pos="0 5 0">
        <joint name="hip_L2" type="hinge" axis="0 0 -1" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
        <geom name="leg_L2" type="capsule" fromto="0 0 0 0 15 0" size="0.4" mass="1e-6" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_L2" pos="0 15 0">
          <joint name="stretch_L2" type="slide" axis="0 1 0" armature="0.01"/>
          <geom name="foot_L2" type="sphere" size="1" mass="1e-6" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_L2" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_L3" pos="-12.5 5 0">
        <joint name="hip_L3" type="hinge" axis="0 0 -1" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
        <geom name="leg_L3" type="capsule" fromto="0 0 0 0 15 0" size="0.4" mass="1e-6" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_L3" pos="0 15 0">
          <joint name="stretch_L3" type="slide" axis="0 1 0" armature="0.01"/>
          <geom name="foot_L3" type="sphere" size="1" mass="1e-6" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_L3" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R1" pos="12.5 -5 0">
        <joint name="hip_R1" type="hinge" axis="0 0 1" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
        <geom name="leg_R1" type="capsule" fromto="0 0 0 0 -15 0" size="0.4" mass="1e-6" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_R1" pos="0 -15 0">
          <joint name="stretch_R1" type="slide" axis="0 -1 0" armature="0.01"/>
          <geom name="foot_R1" type="sphere" size="1" mass="1e-6" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_R1" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R2" pos="0 -5 0">
        <joint name="hip_R2" type="hinge" axis="0 0 1" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
        <geom name="leg_R2" type="capsule" fromto="0 0 0 0 -15 0" size="0.4" mass="1e-6" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_R2" pos="0 -15 0">
          <joint name="stretch_R2" type="slide" axis="0 -1 0" armature="0.01"/>
          <geom name="foot_R2" type="sphere" size="1" mass="1e-6" rgba="0.95 0.9 0.6 1"/>
          <site name="foot_R2" pos="0 0 0" size="0.5"/>
        </body>
      </body>
      <body name="leg_R3" pos="-12.5 -5 0">
        <joint name="hip_R3" type="hinge" axis="0 0 1" limited="true" range="-0.5235987756 0.5235987756" damping="5" armature="10"/>
        <geom name="leg_R3" type="capsule" fromto="0 0 0 0 -15 0" size="0.4" mass="1e-6" rgba="0.45 0.35 0.25 1"/>
        <body name="foot_R3" pos="0 -15 0">
          <joint name="stretch_R3" type="slide" axis="0 -1 0" armature="0.01"/>
          <geom name="foot_R3" type="sphere" size="1" mass="1e-6" rgba="0.95 0.9 0.6 1"/>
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
