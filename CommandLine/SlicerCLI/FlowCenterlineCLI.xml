<?xml version="1.0" encoding="utf-8"?>
<executable>
  <category>Vascular Modeling.Advanced</category>
  <title>Flow Centerline (compute)</title>
  <description><![CDATA[The computation of the Flow Centerline module, run in a process of its own: centerlines from the isobaric surfaces of a steady flow simulation through the vessel. The Flow Centerline module runs it and puts the results in the scene; it can also be run from Python with slicer.cli.run.]]></description>
  <version>0.1.0</version>
  <documentation-url>https://github.com/SlicerFlowCenterline/SlicerFlowCenterline#readme</documentation-url>
  <license>Apache-2.0 (this program links TetGen, AGPL-3.0-or-later: see THIRD-PARTY-NOTICES.md)</license>
  <contributor>SlicerFlowCenterline developers (SlicerFlowCenterline project)</contributor>
  <parameters>
    <label>Input and output</label>
    <description><![CDATA[The vessel, its endpoints and the results.]]></description>
    <geometry type="model" fileExtensions=".vtp">
      <name>inputSurface</name>
      <label>Vessel surface</label>
      <description><![CDATA[The vessel: a closed or open-ended surface model.]]></description>
      <channel>input</channel>
      <index>0</index>
    </geometry>
    <pointfile coordinateSystem="lps">
      <name>endpoints</name>
      <longflag>--endpoints</longflag>
      <label>Endpoints</label>
      <description><![CDATA[Points at the vessel ends: the unselected point is the inlet, the selected points are the outlets (as SlicerVMTK takes them). Empty: the open rims of the surface, or the ends found with Find endpoints.]]></description>
      <channel>input</channel>
    </pointfile>
    <boolean>
      <name>autoEndpoints</name>
      <longflag>--auto_endpoints</longflag>
      <label>Find endpoints</label>
      <description><![CDATA[Find the ends of a closed surface (the widest is the inlet) when no endpoints are given.]]></description>
      <default>false</default>
    </boolean>
    <geometry type="model" fileExtensions=".vtp">
      <name>centerlineModel</name>
      <label>Centerline model</label>
      <description><![CDATA[One polyline per branch segment with Radius, Pressure and Abscissa per point.]]></description>
      <channel>output</channel>
      <index>1</index>
    </geometry>
    <table fileExtensions=".csv">
      <name>measurementsTable</name>
      <label>Measurements</label>
      <description><![CDATA[Per branch: length, tortuosity, curvature, torsion and radii.]]></description>
      <channel>output</channel>
      <index>2</index>
    </table>
    <directory>
      <name>outputFolder</name>
      <longflag>--output_folder</longflag>
      <label>Output folder</label>
      <description><![CDATA[Optional: every output of flowcenterline extract (curves/branch-N.mrk.json, tree.json, paths.vtp, surface.vtp, isobars.vtp).]]></description>
    </directory>
  </parameters>
  <parameters>
    <label>Advanced</label>
    <description><![CDATA[Parameters of the method; units as in flowcenterline --help.]]></description>
    <integer>
      <name>levels</name>
      <longflag>--levels</longflag>
      <label>Isobaric levels</label>
      <description><![CDATA[Number of isobaric levels; 0 follows the geometry (a level every quarter radius of arc length).]]></description>
      <default>@levels@</default>
      <constraints>
        <minimum>0</minimum>
        <maximum>2000</maximum>
        <step>1</step>
      </constraints>
    </integer>
    <double>
      <name>linkFactor</name>
      <longflag>--link_factor</longflag>
      <label>Link distance R' / radius</label>
      <description><![CDATA[Isobar centers closer than this many local radii are linked into the tree.]]></description>
      <default>@linkFactor@</default>
      <constraints>
        <minimum>0.1</minimum>
        <maximum>20</maximum>
        <step>0.1</step>
      </constraints>
    </double>
    <double>
      <name>thinningAngle</name>
      <longflag>--thres1</longflag>
      <label>Thinning angle (degrees)</label>
      <description><![CDATA[Thres1: nodes that turn the path by less than this are thinned out.]]></description>
      <default>@thinningAngle@</default>
      <constraints>
        <minimum>0</minimum>
        <maximum>180</maximum>
        <step>1</step>
      </constraints>
    </double>
    <double>
      <name>thinningDistance</name>
      <longflag>--thres2</longflag>
      <label>Thinning distance / radius</label>
      <description><![CDATA[Thres2: nodes closer than this many local radii are thinned out.]]></description>
      <default>@thinningDistance@</default>
      <constraints>
        <minimum>0</minimum>
        <maximum>10</maximum>
        <step>0.05</step>
      </constraints>
    </double>
    <boolean>
      <name>retetrahedralize</name>
      <longflag>--retetrahedralize</longflag>
      <label>Re-tetrahedralize the pressure samples</label>
      <description><![CDATA[The paper's variant: cut the isobars from a Delaunay tetrahedralization of the pressure samples, slivers removed, instead of the lumen mesh.]]></description>
      <default>false</default>
    </boolean>
    <double>
      <name>minQuality</name>
      <longflag>--min_quality</longflag>
      <label>Minimum tetrahedron quality q'</label>
      <description><![CDATA[With re-tetrahedralization: tetrahedra of quality q = 12/sqrt(2) V / l_rms^3 at or below this are dropped.]]></description>
      <default>@minQuality@</default>
      <constraints>
        <minimum>0</minimum>
        <maximum>0.99</maximum>
        <step>0.01</step>
      </constraints>
    </double>
    <double>
      <name>cellsAcross</name>
      <longflag>--cells_across</longflag>
      <label>Mesh cells across the diameter</label>
      <description><![CDATA[Tetrahedra across the local vessel diameter at the wall.]]></description>
      <default>@cellsAcross@</default>
      <constraints>
        <minimum>2</minimum>
        <maximum>40</maximum>
        <step>1</step>
      </constraints>
    </double>
    <boolean>
      <name>noIntersectionCheck</name>
      <longflag>--no_intersection_check</longflag>
      <label>Skip the self-intersection check</label>
      <description><![CDATA[Do not look for self-intersections of the surface before meshing (faster; for surfaces known to be clean).]]></description>
      <default>false</default>
    </boolean>
    <boolean>
      <name>navierStokes</name>
      <longflag>--navier_stokes</longflag>
      <label>Navier-Stokes flow</label>
      <description><![CDATA[Solve Navier-Stokes instead of Stokes flow.]]></description>
      <default>false</default>
    </boolean>
    <double>
      <name>viscosity</name>
      <longflag>--viscosity</longflag>
      <label>Viscosity (Pa s)</label>
      <description><![CDATA[Dynamic viscosity of the fluid.]]></description>
      <default>@viscosity@</default>
      <constraints>
        <minimum>0.00001</minimum>
        <maximum>10</maximum>
        <step>0.0001</step>
      </constraints>
    </double>
    <double>
      <name>density</name>
      <longflag>--density</longflag>
      <label>Density (kg/m^3)</label>
      <description><![CDATA[Density of the fluid (Navier-Stokes only).]]></description>
      <default>@density@</default>
      <constraints>
        <minimum>1</minimum>
        <maximum>100000</maximum>
        <step>1</step>
      </constraints>
    </double>
    <double>
      <name>inletSpeed</name>
      <longflag>--inlet_speed</longflag>
      <label>Inlet speed (mm/s)</label>
      <description><![CDATA[Mean speed of the inflow, normal to the inlet.]]></description>
      <default>@inletSpeed@</default>
      <constraints>
        <minimum>0.001</minimum>
        <maximum>100000</maximum>
        <step>1</step>
      </constraints>
    </double>
  </parameters>
</executable>
