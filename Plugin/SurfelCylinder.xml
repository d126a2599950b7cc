<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelCylinder" base_proxygroup="surfelkit_base" base_proxyname="AnalyticSurfelSourceBase" class="vtkSurfelCylinderSource" label="Surfel Cylinder">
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
        <Documentation>Diameter of the cylinder, greater than 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="50">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Height of the cylinder, greater than 0.</Documentation>
      </DoubleVectorProperty>
      <!-- The base proxy's properties come first in the panel (ParaView merges base
           definitions before the derived ones), so these get a heading of their own
           rather than appearing to belong to the Perturbation group above them. -->
      <PropertyGroup label="Cylinder">
        <Property name="ResolutionAround" />
        <Property name="ResolutionAlong" />
        <Property name="Diameter" />
        <Property name="Height" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
