<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelSphere" class="vtkSurfelSphereSource" label="Surfel Sphere">
      <Documentation short_help="Surfels of a sphere from a Loop-subdivided octahedron." long_help="Surfels of a sphere from a Loop-subdivided octahedron.">
        The thesis' sphere test surface: an octahedron subdivided SubdivisionLevel times with Loop's scheme, projected onto the sphere after every step, with radial normals. Geodesics on it are great-circle arcs. Each surfel's Radius is the largest distance to its neighbours in the generating triangulation, so the disks reach their neighbours' centres and overlap without holes. The output is a surfel set: points, vertex cells, point arrays Normals and Radius.
      </Documentation>
      <IntVectorProperty name="SubdivisionLevel" command="SetSubdivisionLevel" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="9" />
        <Documentation>Loop subdivisions of the octahedron: 4 * 4^level + 2 surfels (3 to 7 give 258, 1026, 4098, 16386, 65538; 9 gives 1048578).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the sphere, centred at the origin.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseLevel" command="SetNoiseLevel" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Noise along the normals in percent of each surfel's radius: every surfel moves by U[-1, 1] * NoiseLevel / 100 * r (the thesis uses 50 and 100).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NormalJitter" command="SetNormalJitter" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Largest tilt of each normal in degrees, about a uniform random azimuth (the thesis uses 10).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutlierFraction" command="SetOutlierFraction" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Extra outlier surfels as a fraction of the surfel count: copies of random surfels moved along the normal by U[-2r, 2r] (200 % noise).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Seed of all random perturbations: the same seed always gives the same surfels.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Perturbation">
        <Property name="NoiseLevel" />
        <Property name="NormalJitter" />
        <Property name="OutlierFraction" />
        <Property name="Seed" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
