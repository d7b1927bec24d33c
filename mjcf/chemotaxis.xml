<!--
  Chemotaxis world of Beer & Gallagher (1992), section 3, in pixels and the paper's time units.

  A square arena with a food patch; a circular agent moves in the plane on two slide joints
  and one hinge. Two forward-pointing motors sit on opposite sides of the body; with a tiny
  mass and heavy joint damping the body is overdamped, so its velocity is proportional to the
  motor force (terminal speed = force / damping, reached within one step because MuJoCo's
  Euler integrator treats damping implicitly).

  Speeds follow from the numbers below: both motors full on gives 2 * gear / slide damping
  = 10 px per time unit forward; one motor full on turns at gear * 5 px / hinge damping
  = 4 rad per time unit (0.4 rad per 0.1 step, the most that still traces smooth paths).

  Boundary rule: the task clamps the agent's centre to stay one body radius inside the
  arena's half-width (the walls drawn here are for the eye only; contacts are disabled).

  Geoms in group 2 are display-only: the simulation loads this file without them, so a step
  does not pay for their positions, and the renderer draws them. The "body" geom stays: its
  radius is the agent's.

  Task numbers read by the code (<custom>):
    arena_half_width  half the side of the square arena, px
    patch_x, patch_y  centre of the food patch, px (the chemical source)
    patch_radius      radius of the drawn patch, px; the behaviour analysis counts
                      crossings of this disc
  The chemical field and the sensor transform are config keys (task.field_decades,
  task.sensor_transform, task.sensor_gain). The sensor angle is where the sensor sites sit
  (45 degrees either side of the midline, on the rim); the body radius is the "body" geom's.
-->
<mujoco model="chemotaxis">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.1" integrator="Euler" gravity="0 0 0">
    <flag contact="disable" constraint="disable"/>
  </option>
  <!-- No contacts or constraints (and the constraint stage skipped): a tiny mjData (the
       default would take ~14 MB). -->
  <size njmax="10" nconmax="5" nstack="2000"/>

  <custom>
    <numeric name="arena_half_width" data="217.5"/>
    <numeric name="patch_x" data="0"/>
    <numeric name="patch_y" data="0"/>
    <numeric name="patch_radius" data="10"/>
  </custom>

  <visual>
    <global offwidth="800" offheight="800"/>
  </visual>

  <default>
    <geom contype="0" conaffinity="0"/>
    <site size="0.8" rgba="1 0.8 0 1"/>
  </default>

  <worldbody>
    <light pos="0 0 400" dir="0 0 -1" directional="true"/>
    <geom name="floor" group="2" type="plane" size="217.5 217.5 1" rgba="0.93 0.93 0.88 1"/>
    <geom name="patch" group="2" type="cylinder" pos="0 0 0.05" size="10 0.05" rgba="0.2 0.7 0.2 1"/>
    <geom name="wall_east" group="2" type="box" pos="218.5 0 2" size="1 219.5 2" rgba="0.35 0.35 0.35 1"/>
    <geom name="wall_west" group="2" type="box" pos="-218.5 0 2" size="1 219.5 2" rgba="0.35 0.35 0.35 1"/>
    <geom name="wall_north" group="2" type="box" pos="0 218.5 2" size="219.5 1 2" rgba="0.35 0.35 0.35 1"/>
    <geom name="wall_south" group="2" type="box" pos="0 -218.5 2" size="219.5 1 2" rgba="0.35 0.35 0.35 1"/>

    <body name="agent" pos="0 0 1">
      <joint name="x" type="slide" axis="1 0 0" damping="1"/>
      <joint name="y" type="slide" axis="0 1 0" damping="1"/>
      <joint name="heading" type="hinge" axis="0 0 1" damping="6.25"/>
      <!-- Mass 0.001 (a 5 px disc): inertial time constants of 0.001-0.002 time units. -->
      <inertial pos="0 0 0" mass="0.001" diaginertia="0.00625 0.00625 0.0125"/>
      <geom name="body" type="cylinder" size="5 1" rgba="0.15 0.35 0.85 1"/>
      <geom name="heading_marker" group="2" type="box" pos="3 0 1.1" size="2 0.6 0.2" rgba="1 1 1 1"/>
      <site name="sensor_left" pos="3.5355339 3.5355339 1"/>
      <site name="sensor_right" pos="3.5355339 -3.5355339 1"/>
      <site name="sensor_front" pos="5 0 1"/>
      <site name="motor_left" pos="0 5 0" rgba="0.9 0.2 0.2 1"/>
      <site name="motor_right" pos="0 -5 0" rgba="0.9 0.2 0.2 1"/>
    </body>
  </worldbody>

  <actuator>
    <!-- gear: force along the site's x axis, the body's forward direction. -->
    <motor name="left" site="motor_left" gear="5 0 0 0 0 0" ctrllimited="true" ctrlrange="0 1"/>
    <motor name="right" site="motor_right" gear="5 0 0 0 0 0" ctrllimited="true" ctrlrange="0 1"/>
  </actuator>
</mujoco>
