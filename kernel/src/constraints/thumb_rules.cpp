// The thumb's rules: the CMC-MCP flexion bound and the abduction that the MCP (and with the weak
// constraint the IP) follows; the twist within its static limits.
#include <algorithm>
#include <cstddef>

#include "constraints/hand_state.hpp"

namespace signwright::detail {
namespace {

// cmcFE >= ratio (mcpFE - offset) (or = with the equality form): the nearest point of that
// half-plane (line) within both ranges. When the box alone already satisfies the bound, that is
// the nearest point; otherwise the nearest point lies on the line.
void thumbFlexion(HandState& s) {
  const HandConstraintTables& t = s.tables;
  const std::size_t cmcFE = thumbIndex(ThumbDof::CmcFE), mcpFE = thumbIndex(ThumbDof::McpFE);
  const double ratio = t.cmcFlexionRatio, offset = t.cmcFlexionMcpOffset;
  double lo = s.lo[mcpFE], hi = s.hi[mcpFE];
  bool ignored = false;
  intersect(lo, hi, s.lo[cmcFE] / ratio + offset, s.hi[cmcFE] / ratio + offset, ignored);
  const double m0 = s.value(mcpFE), c0 = s.value(cmcFE);
  const bool equality = t.cmcFlexionEquality;
  const auto satisfies = [&](double m, double c) {
    return equality ? near(c, ratio * (m - offset))
                    : c >= ratio * (m - offset) - kFeasibilityTolerance;
  };
  const bool inRange = within(m0, s.lo[mcpFE], s.hi[mcpFE]) && within(c0, s.lo[cmcFE], s.hi[cmcFE]);
  const bool onLine = satisfies(m0, c0);
  // The bound form: the value the active joint (or the box) gives, if the bound then holds.
  bool boxed = false;
  if (!equality && !(inRange && onLine)) {
    double m = std::clamp(m0, s.lo[mcpFE], s.hi[mcpFE]);
    double c = std::clamp(c0, s.lo[cmcFE], s.hi[cmcFE]);
    if (s.isActive(mcpFE)) m = s.activeValue;
    if (s.isActive(cmcFE)) c = s.activeValue;
    if (satisfies(m, c)) {
      s.set(mcpFE, m, s.staticCause(mcpFE));
      s.set(cmcFE, c, s.staticCause(cmcFE));
      boxed = true;
    }
  }
  double u = 0.0;
  if (s.isActive(mcpFE)) {
    u = s.activeValue;
  } else if (s.isActive(cmcFE)) {
    u = s.activeValue / ratio + offset;
  } else {
    u = (s.w[mcpFE] * m0 + ratio * s.w[cmcFE] * (c0 + ratio * offset)) /
        (s.w[mcpFE] + ratio * ratio * s.w[cmcFE]);
  }
  u = std::clamp(u, lo, hi);
  if (!boxed && !(inRange && onLine)) {
    const Cause why{ConstraintGroup::Thumb, t.cmcFlexionRule, t.cmcFlexionSource};
    const bool activeMoved = s.isActive(mcpFE) || s.isActive(cmcFE);
    s.set(mcpFE, u, onLine && !activeMoved ? s.staticCause(mcpFE) : why);
    s.set(cmcFE, ratio * (u - offset), onLine && !activeMoved ? s.staticCause(cmcFE) : why);
  }
}

// mcpAA follows cmcAA (= ratio mcpAA) until the MCP reaches its limit; ipFE may follow mcpAA.
void thumbAbduction(HandState& s) {
  const HandConstraintTables& t = s.tables;
  const std::size_t cmcAA = thumbIndex(ThumbDof::CmcAA), mcpAA = thumbIndex(ThumbDof::McpAA),
                    ipFE = thumbIndex(ThumbDof::IpFE);
  const double abductionRatio = t.cmcAbductionRatio;
  const bool weak = s.options.thumbWeakA.has_value();
  const double a = weak ? static_cast<double>(*s.options.thumbWeakA) : 0.0;
  const auto follow = [&](double cmc) {
    return std::clamp(cmc / abductionRatio, s.lo[mcpAA], s.hi[mcpAA]);
  };
  const double c0 = s.value(cmcAA), ma0 = s.value(mcpAA), ip0 = s.value(ipFE);
  const bool consistent = near(ma0, follow(c0)) && within(c0, s.lo[cmcAA], s.hi[cmcAA]) &&
                          within(ma0, s.lo[mcpAA], s.hi[mcpAA]);
  const bool ipConsistent = !weak || near(ip0, std::clamp(a * ma0, s.lo[ipFE], s.hi[ipFE]));
  if (consistent && ipConsistent && within(ip0, s.lo[ipFE], s.hi[ipFE])) return;
  double cmc = c0;
  if (s.isActive(cmcAA)) {
    cmc = s.activeValue;
  } else if (s.isActive(mcpAA) || (weak && a > 0.0 && s.isActive(ipFE))) {
    // The MCP value the user wants; at a saturated end any CMC beyond the end gives it, so the
    // CMC moves only as far as needed.
    const double wanted =
        s.isActive(mcpAA) ? s.activeValue : std::clamp(s.activeValue / a, s.lo[mcpAA], s.hi[mcpAA]);
    const double exact = wanted * abductionRatio;
    if (wanted >= s.hi[mcpAA]) {
      cmc = std::max(c0, exact);
    } else if (wanted <= s.lo[mcpAA]) {
      cmc = std::min(c0, exact);
    } else {
      cmc = exact;
    }
  }
  cmc = std::clamp(cmc, s.lo[cmcAA], s.hi[cmcAA]);
  const double mcp = follow(cmc);
  const Cause why{ConstraintGroup::Thumb, t.cmcAbductionRule, t.cmcAbductionSource};
  s.set(cmcAA, cmc, consistent || s.isActive(cmcAA) ? s.staticCause(cmcAA) : why);
  s.set(mcpAA, mcp,
        consistent && !s.isActive(cmcAA) && !s.isActive(mcpAA) ? s.staticCause(mcpAA) : why);
  if (weak) {
    const double ip = std::clamp(a * mcp, s.lo[ipFE], s.hi[ipFE]);
    s.set(ipFE, ip,
          ipConsistent && !s.isActive(ipFE)
              ? s.staticCause(ipFE)
              : Cause{ConstraintGroup::Thumb, t.ipWeakRule, t.ipWeakSource});
  } else {
    clampToBox(s, ipFE);
  }
}

}  // namespace

void solveThumb(HandState& s) {
  clampToBox(s, thumbIndex(ThumbDof::CmcTwist));
  if (!s.on(ConstraintGroup::Thumb)) {
    for (ThumbDof joint :
         {ThumbDof::CmcFE, ThumbDof::CmcAA, ThumbDof::McpFE, ThumbDof::McpAA, ThumbDof::IpFE}) {
      clampToBox(s, thumbIndex(joint));
    }
    return;
  }
  thumbFlexion(s);
  thumbAbduction(s);
}

}  // namespace signwright::detail
