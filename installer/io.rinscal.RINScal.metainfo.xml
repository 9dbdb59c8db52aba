<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.rinscal.RINScal</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>RINScal</name>
  <summary>Self-calibration workstation for dual-axis rotational INS</summary>
  <description>
    <p>RINScal calibrates the IMU inside a dual-axis rotational inertial navigation system without
      removing it: it records the raw IMU data while the gimbal follows a rotation path, runs the
      backtracking 39-state Kalman filter self-calibration, archives every session and parameter
      set, and writes a PDF acceptance report. The same program runs headless on a production line.</p>
  </description>
  <launchable type="desktop-id">rinscal.desktop</launchable>
  <provides><binary>rinscal</binary></provides>
  <categories><category>Science</category><category>Engineering</category></categories>
</component>
