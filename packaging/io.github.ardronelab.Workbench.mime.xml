<?xml version="1.0" encoding="UTF-8"?>
<!-- Workspace files of the AR.Drone Lab Workbench (core/io/workspace.h, kWorkspaceSuffix). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-ardrone-lab-workspace">
    <comment>AR.Drone Lab Workbench workspace</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.ardrone-lab.json" weight="60"/>
    <icon name="io.github.ardronelab.Workbench"/>
  </mime-type>
</mime-info>
