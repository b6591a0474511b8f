#include "inkshape/core/contour/embedding.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/contour/stack_order.h"
#include "inkshape/core/sketch/errors.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The seed's proof (§3.6): ordered clusters, linear edges and positive-weight harmonic panels give
// a topological embedding, every stack strictly ordered.
TEST(Embedding, EveryStackIsStrictlyOrdered) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus()}) {
    const Paneled p = paneled(d);
    const std::vector<double> z = embed_paneling(p.drawing, p.triangulation, p.paneling);
    EXPECT_EQ(stack_order_violations(p.paneling, z), 0u);
  }
}

// The ordering springs hold the clusters over one vertex about a unit apart (seed §3.6: rest
// length one), against the inter-stack springs.
TEST(Embedding, ClustersOverAVertexAreAboutAUnitApart) {
  const Paneled p = paneled(tilted_torus());
  const std::vector<double> z = embed_paneling(p.drawing, p.triangulation, p.paneling);
  for (const auto& clusters : p.paneling.vertex_clusters)
    for (const auto& [front, back] : p.paneling.order)
      if (std::count(clusters.begin(), clusters.end(), front) && std::count(clusters.begin(), clusters.end(), back)) {
        EXPECT_GT(z[front] - z[back], 0.8);
        EXPECT_LT(z[front] - z[back], 2.5);
      }
}

// A drawing without junctions is the seed's special case: one cluster, a flat embedding, its two
// sheets at one depth until the inflation separates them.
TEST(Embedding, ASimpleOutlineIsFlat) {
  const Paneled p = paneled(labeled("circle"));
  const std::vector<double> z = embed_paneling(p.drawing, p.triangulation, p.paneling);
  for (double v : z) EXPECT_NEAR(v, z[0], 1e-9);
}

// The ordering springs let go at d = 1, so the minimum sits on a kink of the energy; a line search
// reaches it (plain Newton steps jumped across it for ever and stopped wherever the last left them).
// A solve that does not converge is an error.
TEST(Embedding, NewtonConvergesOnTheKinkOrSaysItDidNot) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus()}) {
    const Paneled p = paneled(d);
    EXPECT_NO_THROW(embed_paneling(p.drawing, p.triangulation, p.paneling));
    EmbeddingOptions o;
    o.max_newton_steps = 1;
    EXPECT_THAT([&] { embed_paneling(p.drawing, p.triangulation, p.paneling, o); },
                testing::ThrowsMessage<NumericalFailure>(testing::HasSubstr("did not converge in 1 steps")));
  }
}

}  // namespace
}  // namespace inkshape::core
