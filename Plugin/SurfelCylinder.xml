<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelCylinder" class="vtkSurfelCylinderSource" label="Surfel Cylinder">
      <Documentation short_help="Surfels of an open cylinder about the z axis." long_help="Surfels of an open cylinder about the z axis.">
        The thesis' cylinder test surface: equal angles around times equidistant rings along, outward normals, no caps. The defaults are the thesis' 50 m x 50 m cylinder of 5002 surfels; its 30 m x 30 m one has 201 x 60 = 12060. Geodesics on it are straight lines on the unrolled cylinder. Each surfel's Radius is the largest distance to its neighbours in the generating triangulation, so the disks reach their neighbours' centres and overlap without holes. The output is a surfel set: points, vertex cells, point arrays Normals and Radius.
      </Documentation>
      <IntVectorProperty name="ResolutionAround" command="SetResolutionAround" number_of_elements="1" default_values="122">
        <IntRangeDomain name="range" min="3" />
        <Documentation>Surfels around each ring, at equal angles.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ResolutionAlong" command="SetResolutionAlong" number_of_elements="1" default_values="41">
        <IntRangeDomain name="range" min="2" />
        <Documentation>Equidistant rings along the axis (z from -Height/2 to Height/2).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Diameter" command="SetDiameter" number_of_elements="1" default_values="50">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Diameter of the cylinder.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="50">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Height of the cylinder.</Documentation>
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
