<?xml version="1.0" encoding="UTF-8"?>
<!-- What software centres show of Gimbal Lab (AppStream; `appstreamcli validate` checks it). -->
<component type="desktop-application">
  <id>io.github.gimballab.GimbalLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Gimbal Lab</name>
  <summary>Euler angles, quaternions and gimbal lock, for teaching</summary>
  <description>
    <p>
      Gimbal Lab teaches rotations and gimbal lock on a projector, in a window or in a
      browser. Students drag sliders and watch a biplane gunner's mount lose a degree of
      freedom at 90° elevation, a three-ring gimbal lock in any of the twelve Euler
      sequences, and why spacecraft use quaternions.
    </p>
    <p>Six labs, each with lesson steps that ask before they answer:</p>
    <ul>
      <li>the gunner's azimuth/elevation mount and its velocity ellipse</li>
      <li>Euler angles for all 12 sequences, intrinsic and extrinsic, and the inverse problem</li>
      <li>rate kinematics: Euler angles against Euler parameters near lock</li>
      <li>quaternion attitude control with its Lyapunov function, and unwinding</li>
      <li>interpolation between attitudes: Euler angles against slerp and nlerp</li>
      <li>inertial platforms: three gimbals against four</li>
    </ul>
    <p>
      Teachers can write their own lesson steps as text files, in any language. The
      command line converts rotations, runs every simulation as CSV or JSON, and renders
      pictures and animated GIFs for slides.
    </p>
  </description>
  <launchable type="desktop-id">io.github.gimballab.GimbalLab.desktop</launchable>
  <provides>
    <binary>gimbal-lab</binary>
  </provides>
  <categories>
    <category>Education</category>
    <category>Physics</category>
  </categories>
  <keywords>
    <keyword>rotation</keyword>
    <keyword>Euler angles</keyword>
    <keyword>quaternion</keyword>
    <keyword>gimbal lock</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-21"/>
  </releases>
</component>
