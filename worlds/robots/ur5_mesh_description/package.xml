<?xml version="1.0"?>
<package format="3">
  <name>ur5_mesh_description</name>
  <version>0.1.0</version>
  <description>A UR5-like arm with generated collision meshes (scripts/make-mesh-arm).</description>
  <maintainer email="none@example.org">skill-harness</maintainer>
  <license>MIT</license>
</package>
