<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="GraphGeodesics" class="vtkGraphGeodesics" label="Graph Geodesics">
      <Documentation
        short_help="Fast geodesic distances and paths on the eSIG."
        long_help="Shortest-path distances on the surfel graph from a set of source surfels, and the path to a target surfel.">
        Computes the point array GeodesicDistance: the shortest-path length on the eSIG
        from the nearest source surfel (thesis section 2.3.2). Surfels no source reaches
        get NaN and Reachable = 0, and a warning says how many. With a target id, the
        second output is the shortest path as a polyline with the field array Length,
        found by a bidirectional A* search. The input may be a surfel set (the eSIG is
        built with the thesis defaults) or the output of Surfel Graph (its lines are the
        graph).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surfel set, or the output of Surfel Graph.</Documentation>
      </InputProperty>
      <OutputPort name="Surfels" index="0" />
      <OutputPort name="Path" index="1" />
      <IdTypeVectorProperty name="SourceIds" command="AddSourceId" clean_command="RemoveAllSourceIds"
        repeat_command="1" number_of_elements_per_command="1" default_values="0" number_of_elements="1">
        <Documentation>Point ids of the source surfels; distances are to the nearest of them.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="TargetId" command="SetTargetId" number_of_elements="1" default_values="-1">
        <Documentation>Point id of the surfel the path leads to; -1 for no path.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="ComputeDistanceField" command="SetComputeDistanceField" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Compute GeodesicDistance for every surfel; off computes only the path.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SurfelKit" />
        <RepresentationType view="RenderView" type="Point Gaussian" port="0" />
        <SurfelSplats port="0" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
