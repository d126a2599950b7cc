<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="EnergyGeodesic" class="vtkEnergyGeodesic" label="Energy Geodesic">
      <Documentation
        short_help="Accurate geodesics between surfels by energy minimisation."
        long_help="Geodesic polylines between pairs of surfels: the eSIG shortest path, refined by minimising length plus distance-to-surface terms.">
        The accurate geodesics of thesis section 2.4. Starting from the eSIG shortest path
        between the start and end surfel, the interior points of a piecewise-linear path
        move to minimise E = sum |v_(i+1) - v_i|^2 + alpha sum d^2(v_i) + beta sum
        d^4(m_i) / |v_(i+1) - v_i|^2, where d is the distance to the surface model (the
        nearest surfel disk, or the MLS surface) and m_i are the segment midpoints;
        control points are added where the path turns sharply or a midpoint lies far
        from the surface. Method Hofer-Pottmann runs that baseline on the MLS surface
        instead. The first output holds one polyline per pair with the field arrays
        Length and InitialLength (one tuple per pair, in order) and the cell arrays
        Length, InitialLength, Iterations, Converged, LeftSurface, StartId and EndId
        (LeftSurface is 1, with a warning, where the minimised path left the surface and was
        minimised again in pieces between eSIG path vertices: across a gap between two
        sheets whose disks overlap, Surfels model, or through a part thinner than the
        surface model resolves, where a path of 10 mean radii or more came out under half
        its eSIG path, either model;
        paths more than 1.5 times as long as their eSIG path are warned of); the second
        output holds the eSIG initial paths with Length, so both can be shown together.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surfel set: points with Normals and Radius point arrays. The
        output of a Surfel Graph works too: its edges (line cells, with its EdgeCount
        field) are then the eSIG the initial paths run on, as in Graph Geodesics;
        otherwise (other line cells are ignored) the filter builds the eSIG with Surfel
        Graph's defaults.</Documentation>
      </InputProperty>
      <OutputPort name="Geodesic" index="0" />
      <OutputPort name="Initial Path" index="1" />
      <IdTypeVectorProperty name="StartId" command="SetStartId" number_of_elements="1" default_values="0">
        <Documentation>Point id of the surfel the geodesic starts at (used when IdPairs is empty).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="EndId" command="SetEndId" number_of_elements="1" default_values="1">
        <Documentation>Point id of the surfel the geodesic ends at (used when IdPairs is empty).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="IdPairs" command="AddIdPairId" clean_command="RemoveAllIdPairs"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>A batch of (start, end) point-id pairs, one polyline each, as one flat list s0 e0 s1 e1 ...; when given, they replace StartId and EndId. A list of odd length is refused. The pairs run on every core (one at a time for SurfaceModel MLS on noisy input), with the same results as one after another; a single pair (StartId, EndId) shares its energy evaluations among up to 4 cores instead.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Energy" />
          <Entry value="1" text="Hofer-Pottmann" />
        </EnumerationDomain>
        <Documentation>Energy: the energy minimisation of the thesis. Hofer-Pottmann: the baseline that moves each vertex towards the midpoint of its neighbours in the tangent plane of the MLS surface and projects it back.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceModel" command="SetSurfaceModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Surfels" />
          <Entry value="1" text="MLS" />
        </EnumerationDomain>
        <Documentation>The surface the distance d refers to: Surfels (the nearest surfel disk) or MLS (the projection onto the moving-least-squares surface). Hofer-Pottmann always uses the MLS surface. MLS costs 3-45 times more per path than Surfels on clean input and 4-21 times more on noisy input (0.18-0.20 s per path on average on 65,000 noisy surfels; turning MultiResolution off cuts that several times; the surfels are moved onto the noise-averaging surface as the paths reach them: set-up and first path 2.2 s on 262,000 noisy surfels, 5.4 s on a million); on noisy planes and cylinders it is the more accurate of the two.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>alpha: weight of the squared distances of the path points to the surface (thesis: 0.7). Above 1000 (Alpha or Beta) the filter warns: a stiff penalty holds the path near where it starts, and it comes out long (on a sphere: EG 0.15 % at 3,000, 12 % at 10^6). To end the path on the surface, use PenaltyRounds instead.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>beta: weight of the midpoint term d^4(m_i) / |v_(i+1) - v_i|^2, which keeps segments from cutting through the surface (thesis: 0.7).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="1e-7"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Stop when the relative change of the energy (Hofer-Pottmann: of the length) falls below this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="500"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Cap on the conjugate-gradient iterations of each minimisation (Hofer-Pottmann: on its sweeps). A path is minimised once, then again in each multi-resolution and penalty round (and per piece where it left the surface), so the cell array Iterations, their sum, can exceed it; the cell array Converged tells whether the last minimisation reached the tolerance first.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvatureThreshold" command="SetCurvatureThreshold" number_of_elements="1"
        default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Degrees: where the path turns more sharply at a vertex, control points are added at the midpoints beside it; the multi-resolution rounds split a segment when its length times the path's curvature (measured over two mean surfel radii) exceeds it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DistanceThreshold" command="SetDistanceThreshold" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>k: a midpoint farther from the surface than the mean plus k standard deviations of the midpoint distances gets a control point.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MultiResolution" command="SetMultiResolution" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Thesis 2.4.4: minimise, add control points where the path curves, and minimise again, up to MaxRefinements rounds; a finer path is kept only while it does not start following surfel noise.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxRefinements" command="SetMaxRefinements" number_of_elements="1" default_values="6"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Up-sampling rounds of the multi-resolution scheme.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="MultiResolution" value="1" /></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="MlsBandwidth" command="SetMlsBandwidth" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1000" />
        <Documentation>Bandwidth h of the MLS surface's Gaussian weights as a multiple of the mean surfel radius (used by SurfaceModel MLS and by Hofer-Pottmann). Energy on SurfaceModel MLS fits it to the noise-averaged surfels on input measured noisy (see NoiseThreshold).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MlsFit" command="SetMlsFit" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sphere" />
          <Entry value="1" text="Plane" />
        </EnumerationDomain>
        <Documentation>The local fit of the MLS projection (SurfaceModel MLS and Hofer-Pottmann). Sphere: an algebraic sphere fitted to the nearby surfels (APSS), which stays on curved surfaces. Plane: the plane through their weighted centroid with their weighted mean normal (Alexa et al.), the operator of the thesis' time, which shrinks curved surfaces by about h^2 k / 2.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NoiseThreshold" command="SetNoiseThreshold" number_of_elements="1"
        default_values="0.15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1" max="1000" />
        <Documentation>Method Energy: the noise level of the input is measured as the median distance of the surfel centres to the MLS surface, in mean surfel radii (about 0 on clean data, about 0.25 and 0.5 for offsets uniform in [-r/2, r/2] and [-r, r]). Above this threshold (default 0.15: clean but coarse models, whose relief at the sampling scale reads as noise, measure up to about 0.13), on SurfaceModel Surfels the disks are moved onto an MLS surface wide enough to average the noise, and the path, endpoints included, runs on them (a disk it would move farther than the limit below stays where it is); otherwise a path over noisy disks climbs over the noise (too long) or cuts through the disks on the concave side (too short). On SurfaceModel MLS the MLS surface is fitted to the surfels moved onto that averaging surface (a fit over few noisy neighbours follows the noise), leaving out those it would move farther than noise could have put them: outliers, or a second layer of a scan. That limit is 8 noise levels where the surfels' shifts look like noise alone (Gaussian noise has long tails), 3 where the averaging also moves the surface (coarse models whose relief reads as noise). Negative: never.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseBandwidth" command="SetNoiseBandwidth" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Bandwidth of the noise-averaging MLS surface, which the disks (SurfaceModel Surfels) or the surfels the MLS model is fitted to (SurfaceModel MLS) move onto, as a multiple of the mean surfel radius. 0 chooses it from the measured noise level: 9 sqrt(level), at least 2.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CurvedDisks" command="SetCurvedDisks" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>SurfaceModel Surfels: bend each disk into a spherical cap of the smaller principal curvature that its neighbours' normals show (flat at saddles and along cylinders). Flat tangent disks lie outside a convex surface, so paths riding on them come out long on coarse curved samplings. Turn it off for surfels made from a triangle mesh (SurfelizeMesh): their disks lie in the flat faces, and caps bent across a crease dip under it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PenaltyRounds" command="SetPenaltyRounds" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>Method Energy, penalty continuation: after the multi-resolution scheme, Alpha and Beta are multiplied by PenaltyGrowth this many times and the path is re-minimised from where it is each time. At the thesis' Alpha the springs of L pull a path bent by curvature k (control point spacing h) about h^2 k / Alpha below the surface, so it comes out short by about (h k)^2 / Alpha, most on coarse models; the stiffer penalty puts the path on the surface model. Default 2 (Alpha ends at 70); 0: off (the thesis' energy alone).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PenaltyGrowth" command="SetPenaltyGrowth" number_of_elements="1" default_values="10"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="1000000" />
        <Documentation>Factor Alpha and Beta grow by in each penalty round (see PenaltyRounds).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Energy">
        <Property name="Alpha" />
        <Property name="Beta" />
        <Property name="PenaltyRounds" />
        <Property name="PenaltyGrowth" />
      </PropertyGroup>
      <PropertyGroup label="Convergence and refinement">
        <Property name="Tolerance" />
        <Property name="MaxIterations" />
        <Property name="CurvatureThreshold" />
        <Property name="DistanceThreshold" />
        <Property name="MultiResolution" />
        <Property name="MaxRefinements" />
        <Property name="MlsBandwidth" />
        <Property name="MlsFit" />
      </PropertyGroup>
      <PropertyGroup label="Noise and disk model">
        <Property name="NoiseThreshold" />
        <Property name="NoiseBandwidth" />
        <Property name="CurvedDisks" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="SurfelKit" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
