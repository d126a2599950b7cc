# The vertices of the unit octahedron with their outward normals (SurfelKit test data).
1 0 0 1 0 0
-1 0 0 -1 0 0
0 1 0 0 1 0
0 -1 0 0 -1 0
0 0 1 0 0 1
0 0 -1 0 0 -1
