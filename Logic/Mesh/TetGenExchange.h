#pragma once
// The files through which MeshLumen hands TetGen's job to the
// flowcenterline-tetgen process and takes its result back: the piecewise
// linear complex with the switches, and the tetrahedra with the boundary
// faces. A compact binary format of our own (a magic word, a version, the
// machine's byte order, counts, arrays, an end mark): both processes run on
// one machine. A truncated or garbled file is a ComputeError, never a crash
// or a huge allocation: every count is checked against the file's size and
// every index against the number of points before anything is used.
#include <tetgen.h>

#include <string>

namespace fc {

// Makes `facet` one polygon: the triangle of input points a, b, c (the only
// kind of facet MeshLumen gives TetGen).
void SetTriangleFacet(tetgenio::facet& facet, int a, int b, int c);

// Writes the points, the point metrics (if any) and the triangular facets
// with their markers of `in` (TetGen's input as MeshLumen builds it: one
// polygon of three vertices per facet, firstnumber 0). Throws ComputeError
// when the file cannot be written.
void WriteTetGenInput(const std::string& path, const std::string& switches, const tetgenio& in);

// Reads what WriteTetGenInput wrote into an empty `in`; returns the switches.
std::string ReadTetGenInput(const std::string& path, tetgenio& in);

// TetGen's result: Status 0 with the mesh, or the int TetGen threw (1 also
// for std::bad_alloc) with no mesh.
// Writes the points, the tetrahedra (four corners) and the boundary faces
// with their markers of `out`.
void WriteTetGenOutput(const std::string& path, int status, const tetgenio& out);

// Reads what WriteTetGenOutput wrote into an empty `out`; returns the status.
int ReadTetGenOutput(const std::string& path, tetgenio& out);

} // namespace fc
