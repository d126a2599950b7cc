<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelPlane" base_proxygroup="surfelkit_base" base_proxyname="AnalyticSurfelSourceBase" class="vtkSurfelPlaneSource" label="Surfel Plane">
      <Documentation short_help="Surfels of a regular grid in the z = 0 plane." long_help="Surfels of a regular grid in the z = 0 plane.">
        The thesis' plane test surface: a grid of square cells centred at the origin with normals +z (the thesis uses 50 x 50 and 100 x 100). Geodesics on it are straight segments. Each surfel's Radius is the largest distance to its neighbours in the generating triangulation, so the disks reach their neighbours' centres and overlap without holes. The output is a surfel set: points, vertex cells, point arrays Normals and Radius.
      </Documentation>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="2" default_values="50 50">
        <IntRangeDomain name="range" min="2 2" />
        <Documentation>Surfels along x and y (at least 2 each).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Size" command="SetSize" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Length of the longer side, greater than 0; cells are square, with spacing Size / (max(Resolution) - 1).</Documentation>
      </DoubleVectorProperty>
      <!-- The base proxy's properties come first in the panel (ParaView merges base
           definitions before the derived ones), so these get a heading of their own
           rather than appearing to belong to the Perturbation group above them. -->
      <PropertyGroup label="Plane">
        <Property name="Resolution" />
        <Property name="Size" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
