<?xml version="1.0" encoding="UTF-8"?>
<!-- Mesh formats MeshWire opens. Debian's shared-mime-info knows STL and OBJ (repeated here
     so the desktop entry can name them) but not OFF, PLY or VTK's own formats. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/x-off">
    <comment>Object File Format mesh</comment>
    <glob pattern="*.off"/>
    <magic priority="50">
      <match type="string" value="OFF" offset="0"/>
      <match type="string" value="COFF" offset="0"/>
      <match type="string" value="NOFF" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="model/x-ply">
    <comment>Polygon File Format mesh</comment>
    <glob pattern="*.ply"/>
    <magic priority="50">
      <match type="string" value="ply\n" offset="0"/>
      <match type="string" value="ply\r\n" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="model/stl">
    <comment>STL mesh</comment>
    <glob pattern="*.stl"/>
  </mime-type>
  <mime-type type="model/obj">
    <comment>Wavefront OBJ mesh</comment>
    <glob pattern="*.obj"/>
  </mime-type>
  <mime-type type="application/x-vtk-polydata">
    <comment>VTK XML polygonal data</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.vtp"/>
    <magic priority="50">
      <match type="string" value="&lt;VTKFile" offset="0:256"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-vtk">
    <comment>VTK legacy data</comment>
    <glob pattern="*.vtk"/>
    <magic priority="50">
      <match type="string" value="# vtk DataFile" offset="0"/>
    </magic>
  </mime-type>
</mime-info>
