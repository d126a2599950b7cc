<ServerManagerConfiguration>
  <!-- Properties every analytic surfel source shares (vtkAnalyticSurfelSource), written
       once: SurfelSphere, SurfelPlane and SurfelCylinder derive from this proxy with
       base_proxygroup/base_proxyname. The group is not "sources", so it is never in a
       menu and cannot be created on its own (the VTK class is abstract). -->
  <ProxyGroup name="surfelkit_base">
    <SourceProxy name="AnalyticSurfelSourceBase" class="vtkAnalyticSurfelSource">
      <Documentation short_help="Perturbations shared by the analytic surfel sources.">
        Noise along the normals, tilted normals and outliers of the thesis' test surfaces, all drawn from Seed.
      </Documentation>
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
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
