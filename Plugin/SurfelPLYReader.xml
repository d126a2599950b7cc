<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SurfelPLYReader" class="vtkSurfelPLYReader" label="Surfel PLY Reader">
      <Documentation
        short_help="Reads a surfel PLY file or a PLY mesh as a SurfelKit surfel set."
        long_help="Reads PLY files (ascii, binary little and big endian) holding surfels or a mesh.">
        The vertex properties x y z become the points, nx ny nz the Normals array,
        radius the Radius array and red green blue (or diffuse_red ...) the RGB array,
        whatever their PLY types. Other properties and elements are skipped. A face
        element (vertex_indices) becomes polygons; otherwise every point gets a vertex
        cell. The obj_info lines the Surfel PLY Writer writes become field arrays again.
        A truncated or corrupt file fails with one error naming the line (ascii)
        or the byte offset (binary) of the problem.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The PLY file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply" file_description="SurfelKit surfel PLY" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
        <SurfelSplats />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
