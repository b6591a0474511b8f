#include "inkshape/core/blobs/blob.h"

#include <algorithm>
#include <chrono>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

double blob_cell_size(double width, const BlobOptions& o) {
  return std::clamp(width / o.cells_per_width, o.min_cell, o.max_cell);
}

ImplicitRemeshOptions blob_remesh_options(double width, const BlobMeshOptions& m) {
  ImplicitRemeshOptions r;
  r.max_edge = std::max(m.max_edge_widths * width, m.min_edge_px * m.pixel);
  r.min_edge = m.min_edge_px * m.pixel;
  r.max_error = m.chord_error_px * m.pixel;
  r.max_offset = m.max_offset_px * m.pixel;
  r.iterations = m.iterations;
  r.max_triangles = m.max_triangles;
  return r;
}

Blob polygonize_blob(VariationalImplicit surface, double width, const BlobOptions& o) {
  std::vector<Eigen::Vector3d> seeds;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const Constraint& c : surface.constraints()) {
    if (c.value == 0.0) seeds.push_back(c.position);
    lo = lo.cwiseMin(c.position);
    hi = hi.cwiseMax(c.position);
  }
  // The surface of a sensible fit stays near its constraints; a box twice their size catches one
  // that does not.
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(0.5 * (hi - lo).maxCoeff() + width);
  PolygonizeOptions po;
  po.cell_size = o.mesh.remesh ? std::clamp(width / o.mesh.polygonize_cells_per_width, o.min_cell,
                                            std::max(o.min_cell, o.mesh.polygonize_max_cell))
                               : blob_cell_size(width, o);
  po.bounds_min = lo - margin;
  po.bounds_max = hi + margin;
  const VariationalImplicit& f = surface;
  ScalarField field{[&f](const Eigen::Vector3d& x) { return f.value(x); },
                    [&f](const Eigen::Vector3d& x, Eigen::Vector3d& g) { return f.value_and_gradient(x, g); }};
  const auto t0 = std::chrono::steady_clock::now();
  Blob b;
  b.stats = polygonize(field, seeds, po);
  const double finest = std::max(o.min_cell, (hi - lo).maxCoeff() / o.max_cells_per_extent);
  while (b.stats.missed_seeds > 0 && po.cell_size > finest) {
    po.cell_size = std::max(finest, po.cell_size / 2);
    b.stats = polygonize(field, seeds, po);
  }
  if (b.stats.reached_bounds)
    throw NumericalFailure("the implicit surface is not bounded near its constraints (polygonizer left the box)");
  if (b.stats.mesh.triangles.empty())
    throw NumericalFailure("the implicit surface is thinner than the finest polygonizer cell: no mesh");
  b.mesh = std::move(b.stats.mesh);
  b.stats.mesh = {};
  if (o.mesh.remesh) {
    const auto t1 = std::chrono::steady_clock::now();
    b.polygonize_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    ImplicitRemeshing r = remesh_on_implicit(b.mesh, field, blob_remesh_options(width, o.mesh));
    if (r.remeshed) b.mesh = std::move(r.mesh);
    b.remesh_capped = r.capped;
    b.stats.field_evaluations += r.field_evaluations;
    b.remesh_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  }
  b.surface = std::move(surface);
  b.width = width;
  if (!o.mesh.remesh)
    b.polygonize_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

Blob inflate_stroke(const Stroke& stroke, const View& view, const BlobOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const InflationInput in = prepare_inflation(stroke, view, o.inflation);
  VariationalImplicit surface = VariationalImplicit::fit(inflation_constraints(in, view, o.inflation));
  const double fit_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  Blob b = polygonize_blob(std::move(surface), in.width, o);
  b.fit_ms = fit_ms;
  return b;
}

}  // namespace inkshape::core
