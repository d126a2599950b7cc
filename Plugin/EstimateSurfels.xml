<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="EstimateSurfels" class="vtkEstimateSurfels" label="Estimate Surfels">
      <Documentation
        short_help="Turns a point cloud into surfels: normals and radii."
        long_help="Estimates an oriented normal and a disk radius for every point of a plain point cloud.">
        Normals come from a principal component analysis of each point's NeighborCount
        nearest points, refined (NormalFit Quadric) to the normal of a quadric fitted over
        that plane, and are oriented consistently by propagation over the nearest
        neighbour graph along its most parallel pairs first (Hoppe et al.), seeded at the
        highest point of each connected component. With OrientOutward every component is
        then flipped to face outward, which is reliable for closed, evenly sampled
        surfaces; flat open pieces keep normals with positive z. Radius is the distance
        to the RadiusNeighbor-th nearest other point, so that the disks cover the surface
        without holes. The output keeps the input's points and point arrays and adds
        Normals, Radius and one vertex cell per point. Duplicate points are an error. A
        warning says when the neighbourhoods are nearly as thick across their fitted planes
        as they are wide (more than 0.6 times at the median): the points scatter by about
        their spacing, the normals are nearly arbitrary, and NeighborCount should be raised
        (CGAL's sphere_20k.xyz: 120 instead of 10 takes its normals from 42 to 4 degrees off at the median).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>A point cloud (any point set; only its points are used).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NeighborCount" command="SetNeighborCount" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="256" />
        <Documentation>k: points in each normal-estimation neighbourhood, the point itself included. Raise it (to 100 or more) on point clouds whose noise is about their spacing; the filter warns when that is so. 0 chooses it from the points: the smallest of 10, 20, 40, 80 and 160 whose neighbourhoods are at the median no more than 0.6 times as thick as wide, or when none is the thinnest, with the warning (field data NeighborCountUsed, MedianThickness). 1 and 2 are refused: a plane needs at least 3 points.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalFit" command="SetNormalFit" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Plane" />
          <Entry value="1" text="Quadric" />
        </EnumerationDomain>
        <Documentation>Quadric (default): the normal at the point of a quadric height field fitted over the PCA plane to at least 18 neighbours (a 2-jet, as CGAL's jet_estimate_normals), or the plane's where the two differ by over 30 degrees (one-sided rims). Plane: the PCA plane's normal, which is the normal at the neighbourhood's centroid and so off on curved, unevenly sampled surfaces (CGAL's sphere926.pwn, a latitude-longitude grid of a sphere: 1.96 degrees mean error against 0.045).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OrientOutward" command="SetOrientOutward" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Flip each connected component so that its normals face outward (meant for closed surfaces).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RadiusNeighbor" command="SetRadiusNeighbor" number_of_elements="1" default_values="9" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>The radius reaches this nearest other point: 9 covers irregular samplings without holes, 8 suffices on regular grids.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
