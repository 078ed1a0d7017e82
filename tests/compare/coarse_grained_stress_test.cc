// The coarse-grained stress against a lattice whose moduli are known in
// closed form, and its invariances.
#include "compare/coarse_grained_stress.h"
#include "compare/sample_radius.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swellcheck::compare
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    struct StrainTensor
    {
      double xx, xy, yy;
    };

    // A triangular lattice of spacing a with central springs of stiffness k
    // between nearest neighbours, filling a disk of radius `radius`, under
    // the uniform strain `strain` (small strain: elongation a n.eps.n).
    std::vector<ContactForce> strained_triangular_lattice(const double a, const double k,
                                                          const double       radius,
                                                          const StrainTensor strain)
    {
      std::vector<Point> nodes;
      const int          n = static_cast<int>(radius / a) + 2;
      for (int j = -2 * n; j <= 2 * n; ++j)
        for (int i = -2 * n; i <= 2 * n; ++i)
          {
            const Point p{a * (i + 0.5 * j), a * std::sqrt(3.0) / 2.0 * j};
            if (std::hypot(p.x, p.y) <= radius)
              nodes.push_back(p);
          }
      std::vector<ContactForce> contacts;
      const double directions[3][2] = {{1.0, 0.0},
                                       {0.5, std::sqrt(3.0) / 2.0},
                                       {-0.5, std::sqrt(3.0) / 2.0}};
      for (const auto &p : nodes)
        for (const auto &d : directions)
          {
            const Point q{p.x + a * d[0], p.y + a * d[1]};
            if (std::hypot(q.x, q.y) > radius)
              continue;
            const double elongation =
              a * (d[0] * d[0] * strain.xx + 2 * d[0] * d[1] * strain.xy + d[1] * d[1] * strain.yy);
            const double force = -k * elongation; // a stretched spring pulls q back
            ContactForce c;
            c.start    = p;
            c.position = {0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
            c.lx = a * d[0], c.ly = a * d[1];
            c.fx = force * d[0], c.fy = force * d[1];
            contacts.push_back(c);
          }
      return contacts;
    }

    std::vector<ContactForce> random_network(const unsigned seed, const double radius)
    {
      std::mt19937                           rng(seed);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      std::vector<ContactForce>              contacts;
      while (contacts.size() < 2000)
        {
          const Point p{radius * unit(rng), radius * unit(rng)};
          if (std::hypot(p.x, p.y) > radius - 1.0)
            continue;
          ContactForce c;
          c.lx = unit(rng), c.ly = unit(rng);
          c.start    = {p.x - 0.5 * c.lx, p.y - 0.5 * c.ly};
          c.position = p;
          c.fx = unit(rng), c.fy = unit(rng);
          contacts.push_back(c);
        }
      return contacts;
    }
  } // namespace

  TEST(CoarseGrainedStress, TriangularLatticeGivesItsClosedFormModuli)
  {
    // Central-spring triangular lattice: lambda = mu = sqrt(3) k / 4 (2D),
    // so E_2D = 2 k / sqrt(3) and nu = 1/3. Compression positive:
    // sigma = -(lambda tr(eps) I + 2 mu eps).
    const double a = 1.0, k = 1.0, e = 1e-4;
    const double lambda = std::sqrt(3.0) * k / 4.0, mu = lambda;
    const StrainTensor strain{e, 0.3 * e, -0.5 * e};
    const auto contacts = strained_triangular_lattice(a, k, 60.0, strain);

    AnnulusGrid grid;
    grid.inner_radius = 10.0;
    grid.width        = 10.0;
    grid.outer_radius = 60.0;
    const auto profile = annulus_stress_profile(contacts, grid);
    const double trace = strain.xx + strain.yy;
    const double exact_xx = -(lambda * trace + 2 * mu * strain.xx);
    const double exact_yy = -(lambda * trace + 2 * mu * strain.yy);
    const double exact_xy = -2 * mu * strain.xy;
    const double scale    = std::abs(exact_xx);
    // Annuli well inside the lattice (the outermost one sees the cut edge).
    // Tolerance: a lattice does not tile an annulus exactly; the bond length
    // it holds differs from n_c A <l> by O(perimeter / a) bonds out of
    // O(area / a^2), i.e. relatively O(a / width) ~ 1e-1 at most, and in
    // practice far less because the excess and deficit alternate along the
    // edges. Measured (R = 60 a, width 10 a): 1.2e-3 here, 2.5e-3 in the
    // isotropic test below; at width 5 a it grows to 1.1e-2, at 2 a to 6.6e-2.
    // Asserted: 1e-2, four times the largest measured at this width.
    for (std::size_t i = 1; i + 1 < profile.size(); ++i)
      {
        const auto &s = profile[i].cartesian;
        EXPECT_NEAR(s.xx, exact_xx, 1e-2 * scale) << "annulus " << i;
        EXPECT_NEAR(s.yy, exact_yy, 1e-2 * scale) << "annulus " << i;
        EXPECT_NEAR(s.xy, exact_xy, 1e-2 * scale) << "annulus " << i;
        EXPECT_NEAR(s.yx, exact_xy, 1e-2 * scale) << "annulus " << i;
      }
    // The 2D Young's modulus and Poisson ratio that follow from the measured
    // moduli of the middle annulus, from two uniaxial strains.
    const auto uniaxial = [&](const StrainTensor eps) {
      return annulus_stress_profile(strained_triangular_lattice(a, k, 60.0, eps), grid)[2].cartesian;
    };
    const auto   sx     = uniaxial({e, 0.0, 0.0});
    const double c11    = -sx.xx / e, c12 = -sx.yy / e;
    const double E_2d   = (c11 * c11 - c12 * c12) / c11;
    const double nu_2d  = c12 / c11;
    EXPECT_NEAR(E_2d, 2.0 * k / std::sqrt(3.0), 1e-2 * E_2d);
    EXPECT_NEAR(nu_2d, 1.0 / 3.0, 1e-2);
  }

  TEST(CoarseGrainedStress, IsotropicStrainHasNoShearAndEqualPolarComponents)
  {
    const double e        = 1e-4;
    const auto   contacts = strained_triangular_lattice(1.0, 1.0, 60.0, {e, 0.0, e});
    AnnulusGrid  grid;
    grid.inner_radius  = 10.0;
    grid.width         = 10.0;
    grid.outer_radius  = 60.0;
    const double exact = -2.0 * (std::sqrt(3.0) / 4.0 + std::sqrt(3.0) / 4.0) * e;
    const auto   profile = annulus_stress_profile(contacts, grid);
    for (std::size_t i = 1; i + 1 < profile.size(); ++i)
      {
        // Tolerance as in the closed-form test above.
        EXPECT_NEAR(profile[i].polar.xx, exact, 1e-2 * std::abs(exact));
        EXPECT_NEAR(profile[i].polar.yy, exact, 1e-2 * std::abs(exact));
        EXPECT_NEAR(profile[i].polar.xy, 0.0, 1e-2 * std::abs(exact));
      }
  }

  TEST(CoarseGrainedStressProperty, AnnulusStressesSumToTheGlobalLoveWeberStress)
  {
    for (const unsigned seed : {1u, 2u, 3u})
      {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const auto  contacts = random_network(seed, 15.0);
        AnnulusGrid grid;
        grid.inner_radius = 3.0;
        grid.width        = 2.0;
        grid.outer_radius = 15.0;
        const auto profile = annulus_stress_profile(contacts, grid);
        Tensor2    sum;
        double     area = 0.0, weight = 0.0;
        for (const auto &a : profile)
          {
            sum += a.cartesian * a.area;
            area += a.area;
            weight += a.weight;
          }
        EXPECT_NEAR(area, pi * 15.0 * 15.0, 1e-10);
        EXPECT_NEAR(weight, static_cast<double>(contacts.size()), 1e-9); // every contact, whole
        const Tensor2 global = love_weber_stress(contacts, area);
        // Round-off of a sum of ~2000 terms of order 1, over the area.
        const double tolerance = 1e-12 * contacts.size() / area;
        EXPECT_NEAR(sum.xx / area, global.xx, tolerance);
        EXPECT_NEAR(sum.xy / area, global.xy, tolerance);
        EXPECT_NEAR(sum.yx / area, global.yx, tolerance);
        EXPECT_NEAR(sum.yy / area, global.yy, tolerance);
      }
  }

  TEST(CoarseGrainedStressProperty, RotationRotatesTheTensorAndLeavesPolarProfiles)
  {
    for (const unsigned seed : {4u, 5u})
      for (const double theta : {0.3, 2.0, -1.1})
        {
          SCOPED_TRACE("seed " + std::to_string(seed) + ", angle " + std::to_string(theta));
          const auto   contacts = random_network(seed, 12.0);
          const double co = std::cos(theta), si = std::sin(theta);
          const auto   rotate = [&](const double x, const double y) {
            return Point{co * x - si * y, si * x + co * y};
          };
          std::vector<ContactForce> rotated = contacts;
          for (auto &c : rotated)
            {
              c.position       = rotate(c.position.x, c.position.y);
              c.start          = rotate(c.start.x, c.start.y);
              const Point l    = rotate(c.lx, c.ly);
              const Point f    = rotate(c.fx, c.fy);
              c.lx = l.x, c.ly = l.y, c.fx = f.x, c.fy = f.y;
            }
          const double  area = pi * 144.0;
          const Tensor2 s    = love_weber_stress(contacts, area);
          const Tensor2 r    = love_weber_stress(rotated, area);
          // Q s Q^T with Q the rotation.
          const Tensor2 expected{
            co * co * s.xx - co * si * (s.xy + s.yx) + si * si * s.yy,
            co * co * s.xy + co * si * (s.xx - s.yy) - si * si * s.yx,
            co * co * s.yx + co * si * (s.xx - s.yy) - si * si * s.xy,
            si * si * s.xx + co * si * (s.xy + s.yx) + co * co * s.yy};
          const double tolerance = 1e-13 * contacts.size() / area; // round-off
          EXPECT_NEAR(r.xx, expected.xx, tolerance);
          EXPECT_NEAR(r.xy, expected.xy, tolerance);
          EXPECT_NEAR(r.yx, expected.yx, tolerance);
          EXPECT_NEAR(r.yy, expected.yy, tolerance);

          AnnulusGrid grid;
          grid.inner_radius = 2.0;
          grid.width        = 2.0;
          grid.outer_radius = 12.0;
          const auto p0 = annulus_stress_profile(contacts, grid);
          const auto p1 = annulus_stress_profile(rotated, grid);
          ASSERT_EQ(p0.size(), p1.size());
          for (std::size_t i = 0; i < p0.size(); ++i)
            {
              const double tol = 1e-12 * contacts.size() / p0[i].area;
              EXPECT_NEAR(p1[i].polar.xx, p0[i].polar.xx, tol);
              EXPECT_NEAR(p1[i].polar.xy, p0[i].polar.xy, tol);
              EXPECT_NEAR(p1[i].polar.yx, p0[i].polar.yx, tol);
              EXPECT_NEAR(p1[i].polar.yy, p0[i].polar.yy, tol);
            }
        }
  }

  TEST(CoarseGrainedStress, ABranchVectorIsSharedByLength)
  {
    // One radial segment from r = 1 to r = 5 across the edges 3 and 4 of
    // the grid: shares 2/4, 1/4 and 1/4.
    ContactForce c;
    c.start    = {1.0, 0.0};
    c.position = {3.0, 0.0};
    c.lx = 4.0, c.ly = 0.0;
    c.fx = 1.0, c.fy = 0.0;
    AnnulusGrid grid;
    grid.inner_radius  = 3.0;
    grid.width         = 1.0;
    grid.outer_radius  = 5.0;
    const auto profile = annulus_stress_profile({c}, grid, 2);
    ASSERT_EQ(profile.size(), 3u);
    EXPECT_NEAR(profile[0].weight, 0.5, 1e-15);
    EXPECT_NEAR(profile[1].weight, 0.25, 1e-15);
    EXPECT_NEAR(profile[2].weight, 0.25, 1e-15);
    EXPECT_NEAR(profile[1].polar.xx * profile[1].area, 0.25 * 4.0, 1e-14);
  }

  TEST(SampleRadius, SecondMomentRadiusOfKnownShapes)
  {
    // One disk: its own radius.
    EXPECT_NEAR(second_moment_radius({{0.5, -0.25, 3.0}}, {0.5, -0.25}), 1.5, 1e-15);
    // A ring of N equal disks of diameter D at radius rho: R^2 = 2 rho^2 + D^2/4.
    std::vector<Disk> ring;
    for (int i = 0; i < 12; ++i)
      ring.push_back({5.0 * std::cos(i * pi / 6), 5.0 * std::sin(i * pi / 6), 1.0});
    const Point centre = area_centroid(ring);
    EXPECT_NEAR(centre.x, 0.0, 1e-14);
    EXPECT_NEAR(centre.y, 0.0, 1e-14);
    EXPECT_NEAR(second_moment_radius(ring, centre), std::sqrt(2 * 25.0 + 0.25), 1e-13);
  }

  TEST(SampleRadiusProperty, FollowsAHomothetyExactly)
  {
    std::mt19937                           rng(11);
    std::uniform_real_distribution<double> position(-10.0, 10.0), diameter(1.0, 1.2);
    std::vector<Disk>                      disks;
    for (int i = 0; i < 500; ++i)
      disks.push_back({position(rng), position(rng), diameter(rng)});
    const double R = second_moment_radius(disks, area_centroid(disks));
    for (auto &d : disks)
      d.x *= 1.7, d.y *= 1.7, d.diameter *= 1.7;
    EXPECT_NEAR(second_moment_radius(disks, area_centroid(disks)), 1.7 * R, 1e-13 * R);
  }
} // namespace swellcheck::compare
