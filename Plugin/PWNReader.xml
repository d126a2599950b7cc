<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PWNReader" class="vtkSurfelPWNReader" label="PWN Reader">
      <Documentation
        short_help="Reads an .xyz or .pwn point list, with or without normals."
        long_help="Reads one point per line, x y z or x y z nx ny nz, as in CGAL point data.">
        Normals, when present on every line, become the Normals array; every point gets
        a vertex cell. Comments (#) are allowed, and a point count alone on the first
        line is checked against the points found. Lines with another number of values
        are an error naming the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .xyz or .pwn file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="xyz pwn" file_description="SurfelKit point list (XYZ, PWN)" />
        <RepresentationType view="RenderView" type="Point Gaussian" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
