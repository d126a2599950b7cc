<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="GDMDissimilarity" class="vtkGDMDissimilarity" label="GDM Dissimilarity">
      <Documentation
        short_help="Dissimilarity of two shapes by the optimal matching of their GDM row histograms."
        long_help="Compares two GDM descriptors (or ranks a shape against a descriptor database) by the minimum-weight perfect matching of their row histograms.">
        Thesis section 4.6.3. Every row histogram of one descriptor is compared with every
        row histogram of the other (Chi Square, eq. 4.24, or Scale Search, eq. 4.23: the L1
        distance of mean-aligned piecewise-linear densities at the best of 100 scales and 1); the
        exact minimum-weight perfect bipartite matching (Hungarian method) pairs the rows and
        the dissimilarity is the sum of the matched distances. Input and Source are surfel
        sets or meshes (described here with ReferenceCount, BinCount and Seed) or descriptor
        tables from Geodesic Distance Matrix. With DatabaseDirectory, Input is ranked against
        every .gdm descriptor file of that folder instead (Source unused); with AllPairs too,
        the output is the database's N x N dissimilarity matrix, the input of Retrieval
        Scores. The first output is a table: Dissimilarity (pair), Rank, Name, Dissimilarity
        (database), or Name plus one column per model (all pairs), and the field array
        Dissimilarity. The second output is the matching: InputRow, SourceRow, Cost.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>The first shape: a surfel set, a mesh or a GDM descriptor table (not needed with AllPairs).</Documentation>
        <Hints><Optional /></Hints>
      </InputProperty>
      <InputProperty name="Source" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>The second shape: a surfel set, a mesh or a GDM descriptor table (not used with a DatabaseDirectory).</Documentation>
        <Hints><Optional /></Hints>
      </InputProperty>
      <OutputPort name="Dissimilarity" index="0" />
      <OutputPort name="Matching" index="1" />
      <IntVectorProperty name="HistogramDistance" command="SetHistogramDistance" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Chi Square" />
          <Entry value="1" text="Scale Search" />
        </EnumerationDomain>
        <Documentation>Chi Square: 1/2 sum (a_k - b_k)^2 / (a_k + b_k) over the non-empty bins (eq. 4.24, fast). Scale Search: each histogram as a piecewise-linear density rescaled to mean 1, L1 distance minimised over 100 scales in [2/3, 3/2] and s = 1 (eq. 4.23, about 100 times slower).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReferenceCount" command="SetReferenceCount" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="2" max="100000" />
        <Documentation>M for surfel or mesh inputs (descriptor tables and databases carry their own).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BinCount" command="SetBinCount" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="4096" />
        <Documentation>B for surfel or mesh inputs.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Sampling seed for surfel or mesh inputs.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="DatabaseDirectory" command="SetDatabaseDirectory" number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Documentation>A folder of .gdm descriptor files, one per model (named after the model): Input is ranked against all of them. Empty: Input is compared with Source.</Documentation>
        <Hints><UseDirectoryName /></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="AllPairs" command="SetAllPairs" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>With a DatabaseDirectory: output the N x N dissimilarity matrix of the whole database (for Retrieval Scores) instead of a ranking.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SurfelKit" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
