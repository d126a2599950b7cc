<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SurfelPLYWriter" class="vtkSurfelPLYWriter" label="Surfel PLY Writer">
      <Documentation
        short_help="Writes a surfel set or mesh as a surfel PLY file."
        long_help="Writes points, Normals, Radius and RGB (and polygons) as a PLY file.">
        Writes x y z, and nx ny nz, radius, red green blue for whichever of the arrays
        Normals, Radius and RGB the input has (float32, colours as uchar); polygons go
        into a face element; field arrays of one value (Surfelize Mesh's record of its
        mesh) go into the header as obj_info lines. The file is written under a temporary name and renamed
        when complete, so a failed write never leaves a partial file and never damages
        an existing one. Surfel PLY Reader reads the result back exactly.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The surfel set or mesh to write (it must have points).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The PLY file to write; an existing file is replaced only once the new one is complete.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileType" command="SetFileType" number_of_elements="1"
        default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Ascii" />
          <Entry value="2" text="Binary" />
        </EnumerationDomain>
        <Documentation>Binary (little endian, the default) is compact and exact; Ascii is readable text that also reads back exactly.</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="ply" file_description="SurfelKit surfel PLY" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
