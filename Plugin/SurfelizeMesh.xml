<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SurfelizeMesh" class="vtkSurfelizeMesh" label="Surfelize Mesh">
      <Documentation
        short_help="Turns a triangle mesh into surfels, preserving crease and boundary edges."
        long_help="Converts a triangle mesh into a surfel set (thesis 4.3): feature rows along crease and boundary edges, disks at flat vertices and a square lattice on the rest of every triangle.">
        Polygons are triangulated, vertices at the same position welded, degenerate faces
        dropped and the face orientation made consistent (outward on closed meshes).
        Boundary, non-manifold and crease edges (dihedral angle above CreaseAngle) get
        rows of surfels that stick out over the edge by at most OverEdgeError. Flat
        vertices (within FlatnessThreshold of the average plane of their triangles) get a
        disk in that plane; the rest of every triangle is rasterised on a square lattice:
        one surfel per pixel with radius half the pixel diagonal. Lengths are fractions
        of the bounding-box diagonal. The output has Normals, Radius and, when the mesh
        has point or cell colours, RGB interpolated at each surfel. Field data records the
        mesh's crease, boundary and non-manifold edge counts, its Euler characteristic and
        its number of pieces, which Spherical Mapping uses to check the surfels' topology
        exactly.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A polygon mesh (polygons and triangle strips are used; vertices and lines are ignored).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="CreaseAngle" command="SetCreaseAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>theta_t (degrees): an edge whose two triangles meet at a larger dihedral angle is a crease and is preserved.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FlatnessThreshold" command="SetFlatnessThreshold" number_of_elements="1" default_values="0.0002">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>d_t (fraction of the bounding-box diagonal): a vertex farther than this from the area-weighted average plane of its triangles is not flat and gets no vertex disk.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OverEdgeError" command="SetOverEdgeError" number_of_elements="1" default_values="0.0002">
        <DoubleRangeDomain name="range" min="1e-9" max="1" />
        <Documentation>e_max (fraction of the bounding-box diagonal): how far a surfel may stick out over a crease or boundary edge. In TargetCount mode scaled up with RadiusRange's maximum when the target cannot be met otherwise (field data OverEdgeErrorUsed).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusRange" command="SetRadiusRange" number_of_elements="2" default_values="0.0001 0.01">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>[r_min, r_max] (fractions of the bounding-box diagonal): the radius range of feature and vertex surfels, and in TargetCount mode of the lattice surfels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpacingMode" command="SetSpacingMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Spacing" />
          <Entry value="1" text="TargetCount" />
        </EnumerationDomain>
        <Documentation>Spacing: rasterise with LatticeSpacing. TargetCount: find the lattice spacing that yields about TargetCount surfels (within a few percent). When even the coarsest lattice gives too many (the crease rows and small triangles set a floor), OverEdgeError and the maximum radius are scaled up with the spacing by a common factor of at most 100, reported in the field data as OverEdgeErrorUsed, MaxRadiusUsed and FeatureRelaxation (those and LatticeSpacing there are absolute lengths, not fractions of the diagonal); a warning tells when even that cannot reach the target, as on meshes with more small triangles than the target (each gets a surfel).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LatticeSpacing" command="SetLatticeSpacing" number_of_elements="1" default_values="0.002">
        <DoubleRangeDomain name="range" min="1e-6" max="1" />
        <Documentation>h (fraction of the bounding-box diagonal): the side of a lattice pixel.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="SpacingMode" value="0" /></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetCount" command="SetTargetCount" number_of_elements="1" default_values="100000">
        <IntRangeDomain name="range" min="1" max="100000000" />
        <Documentation>The number of surfels wanted in TargetCount mode; to meet it on feature-heavy meshes OverEdgeError and the maximum radius may be relaxed (see SpacingMode).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="SpacingMode" value="1" /></Hints>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
