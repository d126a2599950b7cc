<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkSurfelOFFReader" label="OFF Reader">
      <Documentation
        short_help="Reads an OFF mesh or point set (OFF, NOFF, COFF, CNOFF, 4OFF)."
        long_help="Reads Object File Format meshes and point sets as used by CGAL.">
        Vertices become the points, NOFF normals the Normals array and COFF colours the
        RGB array (integers 0..255 or floats 0..1). Faces with three or more vertices
        become polygons; a file without faces is a point set with one vertex cell per
        point. Comments (#) and blank lines are allowed anywhere. Errors name the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="SurfelKit OFF mesh" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
