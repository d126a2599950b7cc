<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelPlane" class="vtkSurfelPlaneSource" label="Surfel Plane">
      <Documentation short_help="Surfels of a regular grid in the z = 0 plane." long_help="Surfels of a regular grid in the z = 0 plane.">
        The thesis' plane test surface: a grid of square cells centred at the origin with normals +z (the thesis uses 50 x 50 and 100 x 100). Geodesics on it are straight segments. Each surfel's Radius is the largest distance to its neighbours in the generating triangulation, so the disks reach their neighbours' centres and overlap without holes. The output is a surfel set: points, vertex cells, point arrays Normals and Radius.
      </Documentation>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="2" default_values="50 50">
        <IntRangeDomain name="range" min="2 2" />
        <Documentation>Surfels along x and y (at least 2 each).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Size" command="SetSize" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Length of the longer side; cells are square, with spacing Size / (max(Resolution) - 1).</Documentation>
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
