// The attribute coder's pieces: the inverse of Draco's octahedral map, and hostile chunks.
#include "draco_iwavelet/attributes/attribute_coder.h"

#include <cstdlib>

#include "gtest/gtest.h"

namespace {

// Normals are coded in the frame of their prediction, through the inverse of Draco's octahedral map: it
// must give back every vector of L1 norm center_value, at 2 to 10 bits (each
// bit count's map is built the same way up to Draco's 30).
TEST(OctahedralInverseTest, InvertsDracosMapOnEveryVector) {
  for (int bits = 2; bits <= 10; ++bits) {
    SCOPED_TRACE(bits);
    draco::OctahedronToolBox octahedron;
    ASSERT_TRUE(octahedron.SetQuantizationBits(bits));
    const int32_t c = octahedron.center_value();
    int vectors = 0;
    for (int32_t x = -c; x <= c; ++x) {
      const int32_t rest = c - std::abs(x);
      for (int32_t y = -rest; y <= rest; ++y) {
        const int32_t r = rest - std::abs(y);
        for (const int32_t z : {r, -r}) {
          const int32_t v[3] = {x, y, z};
          int32_t s, t, back[3];
          octahedron.IntegerVectorToQuantizedOctahedralCoords(v, &s, &t);
          ASSERT_TRUE(draco_iwavelet::OctahedralToVector(octahedron, s, t, back)) << x << " " << y << " " << z;
          ASSERT_EQ(back[0], x);
          ASSERT_EQ(back[1], y);
          ASSERT_EQ(back[2], z);
          ++vectors;
          if (r == 0) break;
        }
      }
    }
    EXPECT_EQ(vectors, 4 * c * c + 2);  // the lattice points of the L1 sphere
  }
  // Coordinates outside the square have no vector.
  draco::OctahedronToolBox octahedron;
  octahedron.SetQuantizationBits(8);
  int32_t v[3];
  EXPECT_FALSE(draco_iwavelet::OctahedralToVector(octahedron, -1, 0, v));
  EXPECT_FALSE(draco_iwavelet::OctahedralToVector(octahedron, 0, octahedron.max_value() + 1, v));
}

}  // namespace
