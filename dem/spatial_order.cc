#include "dem/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace swellcheck::dem
{
  namespace
  {
    // The bits of v (16 of them) spread to the even bits of the result.
    std::uint32_t spread_bits(std::uint32_t v)
    {
      v &= 0xffffu;
      v = (v | (v << 8)) & 0x00ff00ffu;
      v = (v | (v << 4)) & 0x0f0f0f0fu;
      v = (v | (v << 2)) & 0x33333333u;
      v = (v | (v << 1)) & 0x55555555u;
      return v;
    }
  } // namespace

  std::vector<std::size_t> z_order(const Particles &p)
  {
    const std::size_t n = p.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    if (n < 2)
      return order;
    const auto [x_min, x_max] = std::minmax_element(p.x.begin(), p.x.end());
    const auto [y_min, y_max] = std::minmax_element(p.y.begin(), p.y.end());
    const double extent = std::max(*x_max - *x_min, *y_max - *y_min);
    const double scale  = extent > 0.0 ? 65535.0 / extent : 0.0;
    std::vector<std::uint32_t> code(n);
    for (std::size_t k = 0; k < n; ++k)
      {
        const auto ix = std::uint32_t(std::clamp((p.x[k] - *x_min) * scale, 0.0, 65535.0));
        const auto iy = std::uint32_t(std::clamp((p.y[k] - *y_min) * scale, 0.0, 65535.0));
        code[k]       = spread_bits(ix) | (spread_bits(iy) << 1);
      }
    std::sort(order.begin(), order.end(), [&](const std::size_t a, const std::size_t b) {
      return code[a] != code[b] ? code[a] < code[b] : a < b;
    });
    return order;
  }

  Particles reordered(const Particles &p, const std::vector<std::size_t> &order)
  {
    if (order.size() != p.size())
      throw std::invalid_argument("reordered: " + std::to_string(order.size()) +
                                  " indices for " + std::to_string(p.size()) + " particles");
    Particles q;
    const auto take = [&](auto field) {
      auto &to = q.*field;
      const auto &from = p.*field;
      to.resize(order.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        to[k] = from[order[k]];
    };
    take(&Particles::id);
    take(&Particles::x);
    take(&Particles::y);
    take(&Particles::rotation);
    take(&Particles::vx);
    take(&Particles::vy);
    take(&Particles::omega);
    take(&Particles::diameter);
    take(&Particles::mass);
    take(&Particles::inertia);
    return q;
  }
} // namespace swellcheck::dem
