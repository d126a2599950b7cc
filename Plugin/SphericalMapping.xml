<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SphericalMapping" class="vtkSphericalMapping" label="Spherical Mapping">
      <Documentation
        short_help="Maps a closed genus-0 surfel set onto the unit sphere, preserving geodesic distances."
        long_help="Dense spherical mapping (thesis 3.2): every surfel gets a point on the unit sphere whose arc lengths to reference surfels match the geodesic distances.">
        The dense spherical mapping of thesis section 3.2. ReferenceCount reference surfels
        are picked by farthest point sampling on the eSIG and one shortest-path run per
        reference gives the n x N geodesic distances, normalised so that twice their mean
        (on a sphere: the diameter) spans half a great circle. Method Dense: the references are placed by
        minimising the spherical stress on normalised arc lengths with conjugate gradients,
        every other surfel starts at the interpolation of its nearest references, then the
        rectangular n x N stress is minimised moving the other surfels, all surfels are
        relaxed, and the solution is turned by 90 degrees and relaxed again with the
        surfels near the poles held (steps 3-5, repeated up to Iterations times); last,
        each surfel is fitted once more against 100 random surfels too, at distances
        estimated through the references (step 6, kept only when it lowers the error
        on held-out surfels). Method
        Square Interpolated is the Elad-Kimmel baseline: the references alone, the rest
        interpolated. The first output is the input with the point arrays
        SphereCoordinates (unit vectors, in double), MappingError (eq. 3.3: per surfel,
        the relative RMS mismatch of arc and geodesic distances to 100 random surfels) and
        Folded (1 on the folded surfels; over 1 % of them, a warning), and
        the field arrays RMSMappingError, Stress, FoldedFraction (the share of surfels on
        faces turned over on the sphere for a mesh; for a point set, of surfels whose
        neighbourhood comes out mirrored), DistanceScale and ReferenceIds; the second output holds the same surfels placed on the unit sphere.
        The input must be one closed genus-0 surface: several connected components,
        boundaries (holes) and, for meshes, an Euler characteristic other than 2 are
        refused with an error that says which. The output of Surfelize Mesh is checked
        against the mesh it came from (its field data), exactly, instead of by the
        point-set boundary and handle tests. A point set whose distance front shows a
        handle (or an eSIG edge bridging parts that nearly touch) is mapped with a warning
        that says where; one with many boundary-like surfels in small groups (the tips of
        spikes and thin pleats, or small holes) with a warning that says so.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surfel set of one closed genus-0 surface: points with Normals and Radius point arrays (polygons or triangle strips, when present, are checked for genus 0). A mesh without Normals or Radius (an OFF file as read) gets surfels at its vertices from its faces.</Documentation>
      </InputProperty>
      <OutputPort name="Surfels" index="0" />
      <OutputPort name="Sphere" index="1" />
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dense" />
          <Entry value="1" text="Square Interpolated" />
        </EnumerationDomain>
        <Documentation>Dense: the rectangular n x N stress of the thesis, every surfel placed by its own geodesic distances; on a mesh it also tries a second start from one round of the Bijective map (MeshStartRounds) and keeps it where the stress and the held-out error end lower (bunny00 at Seed 0: mapping error 0.197 -> 0.174). Square Interpolated: the Elad-Kimmel baseline, the square stress of the references only, the other surfels interpolated.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReferenceCount" command="SetReferenceCount" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="4" max="10000" />
        <Documentation>n, the number of reference surfels picked by farthest point sampling on the eSIG (clamped to the number of surfels). Memory grows as n times the number of surfels. Under 10, parts of the map can come out mirrored (a surfel's few distances fit its mirror image almost as well; 4 references of a sphere lie on one great circle), and the fold warning says so.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <Documentation>Seed of the farthest point sampling's start and of the 100 random surfels of the mapping error; the same seed gives the same result.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Outer iterations of steps 3-5 (Dense only); 0 stops after the interpolation of step 2.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="1e-4"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Steps 3-5 stop early when an outer iteration lowers the stress by less than this fraction.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FoldRepair" command="SetFoldRepair" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Fold repair after the last step (off by default, both methods): each mirrored patch (an ear, a limb) is reflected across the great circle nearest its rim, then untangling passes move folded surfels toward their neighbours only where no fan triangle folds. Measured with Dense n = 100, Seed 1: bunny00 20.5 % of the faces folded before, 2.4 % after, but the mapping error rises 0.180 to 0.226 (camel 48.5 % to 13.2 %, error 0.170 to 0.331); it does not reach 1 % on the limbed models.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Bijective" command="SetBijective" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Bijective (fold-free) mapping, off by default; Dense and meshes only (an input with polygons or triangle strips: a point set is refused with an error, as the start and the guard need triangles). Instead of steps 3-6, the Tutte embedding of the mesh lifted to the sphere (fold-free) is fitted to the same distances: Gauss-Newton targets, then per-vertex Newton steps with a barrier on the signed area of the incident triangles, each limited so that no triangle turns over; only triangles that the start crushed may come out turned over, where their signed area is too small for its sign to be sure (camel: 6 of 19,536; bull: 86 of 12,396, with a warning). Measured with Dense n = 100, Seed 1 (faces folded, mapping error; without it -> with it): bunny00 19.5 % / 0.178 -> 0 % / 0.184, camel 49.4 % / 0.173 -> 0.03 % / 0.268, bull 33.7 % / 0.159 -> 0.7 % / 0.248, armadillo 40.9 % / 0.197 -> 0 % / 0.284, homer 41.8 % / 0.150 -> 0 % / 0.194, blobby 0 % / 0.143 -> 0 % / 0.143; bunny00 takes about 1.3 times as long (18.7 s against 14.0 s on a loaded 2-core machine). FoldRepair is ignored when this is on.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="BijectiveRounds" command="SetBijectiveRounds" number_of_elements="1" default_values="30"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Rounds of the bijective mode: each gives every vertex a Gauss-Newton target, then guarded sweeps move the vertices toward them. The cost is proportional to the rounds. More rounds help where the start crushed limbs (camel, Seed 1: 0.268 with 30, 0.259 with 60) and not elsewhere (homer: 0.194 with 30, 0.197 with 60).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Bijective" value="1" /></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="MeshStartRounds" command="SetMeshStartRounds" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Dense on a mesh: rounds of the fold-free map that gives the second start (0 turns it off). After steps 3-6, the map restarts from one round of the Bijective mode's map and step 3; when that alone is already below the first result's stress, steps 4-6 follow, and the result is kept where its stress and held-out error end lower (field data MeshStartKept). bunny00 at Seed 0: mapping error 0.197 to 0.174. Where it is not kept it adds 0.1-1.2 s on libcgal-demo's meshes and about a third of the time on a 134,000-vertex ellipsoid mesh.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="Method" value="0" /></Hints>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
