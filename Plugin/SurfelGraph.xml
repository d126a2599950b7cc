<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SurfelGraph" class="vtkSurfelGraph" label="Surfel Graph">
      <Documentation
        short_help="Extended sphere-of-influence graph (eSIG) of a surfel set."
        long_help="Joins surfels whose spheres of influence meet and whose normals agree, then prunes long edges per surfel.">
        The eSIG of the thesis (section 2.3.1): each surfel gets a sphere of influence
        whose radius is the distance to its k-th nearest neighbour, or its own Radius if
        larger. Surfels whose spheres meet are joined when their normals differ by less
        than the maximum normal angle, or by more on the two faces of a sharp crease
        (JoinSharpCreases); every surfel then drops its edges longer than
        Q3 + f * IQR of its own edge lengths. The output shows the graph as lines with the
        cell array EdgeLength, and field data VertexCount, EdgeCount and ComponentCount.
        Feed it to Graph Geodesics to compute distances on exactly this graph. The normal
        test needs consistently oriented normals: when more than 2 % of the neighbouring
        pairs lie side by side with opposite normals, a warning says the normals look
        flipped (Estimate Surfels recomputes and orients them).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_normals" attribute_type="point" number_of_components="3" optional="1" />
        <Documentation>A surfel set: points with Normals and Radius point arrays.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NeighborCount" command="SetNeighborCount" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>k: each sphere of influence reaches at least the k-th nearest neighbour (thesis: 4).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseSurfelRadius" command="SetUseSurfelRadius" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Grow each sphere of influence to at least the surfel's Radius.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseNormals" command="SetUseNormals" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Reject edges between surfels whose normals differ by the maximum normal angle or more.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxNormalAngle" command="SetMaxNormalAngle" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>theta_t in degrees: slightly more than a right angle (default 100).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="UseNormals" value="1" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxChordTilt" command="SetMaxChordTilt" number_of_elements="1" default_values="45"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="90" />
        <Documentation>Margin in degrees of the chord tilt test (90 turns it off): an edge is dropped when its chord leaves the two surfels' mean tangent plane by more than half their normal angle plus this margin. A crease tilts a chord by at most half the normal angle; steeper chords join sheets stacked along their normals (a flap lying on the surface, lips), which the normal test lets through.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="UseNormals" value="1" /></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="JoinSharpCreases" command="SetJoinSharpCreases" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Keep pairs whose normals differ by more than MaxNormalAngle when they lie on the two faces of a sharp crease (not in the thesis): each lies below the other's tangent plane (convex) or each above (concave), each lies within its sphere of influence of the line where the two planes meet, the normals are at most 170 degrees apart, and each surfel is flat on its own side (two or more of its nearest neighbours have normals within 30 degrees of its own, and the chords to them lie within 11.5 degrees of its tangent plane), which noisy normals are not. Without it a surfelized tetrahedron falls apart into its faces; the two sides of a thin plate stay apart either way.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="UseNormals" value="1" /></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="PruneLongEdges" command="SetPruneLongEdges" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Drop, per surfel, the edges longer than Q3 + f * IQR of its edge lengths.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="IQRFactor" command="SetIQRFactor" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>f in the pruning threshold Q3 + f * (Q3 - Q1) (thesis: 1).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state" property="PruneLongEdges" value="1" /></Hints>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SurfelKit" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
