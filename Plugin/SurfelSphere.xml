<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelSphere" base_proxygroup="surfelkit_base" base_proxyname="AnalyticSurfelSourceBase" class="vtkSurfelSphereSource" label="Surfel Sphere">
      <Documentation short_help="Surfels of a sphere from a Loop-subdivided octahedron." long_help="Surfels of a sphere from a Loop-subdivided octahedron.">
        The thesis' sphere test surface: an octahedron subdivided SubdivisionLevel times with Loop's scheme, projected onto the sphere after every step, with radial normals. Geodesics on it are great-circle arcs. Each surfel's Radius is the largest distance to its neighbours in the generating triangulation, so the disks reach their neighbours' centres and overlap without holes. The output is a surfel set: points, vertex cells, point arrays Normals and Radius.
      </Documentation>
      <IntVectorProperty name="SubdivisionLevel" command="SetSubdivisionLevel" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="9" />
        <Documentation>Loop subdivisions of the octahedron: 4 * 4^level + 2 surfels (3 to 7 give 258, 1026, 4098, 16386, 65538; 9 gives 1048578).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the sphere, centred at the origin; must be greater than 0.</Documentation>
      </DoubleVectorProperty>
      <!-- The base proxy's properties come first in the panel (ParaView merges base
           definitions before the derived ones), so these get a heading of their own
           rather than appearing to belong to the Perturbation group above them. -->
      <PropertyGroup label="Sphere">
        <Property name="SubdivisionLevel" />
        <Property name="Radius" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
