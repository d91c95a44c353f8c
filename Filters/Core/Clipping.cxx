#include "Clipping.h"

namespace scanshade
{
namespace
{

// Signed distance to a plane, positive inside: near plane z + w >= 0, far plane w - z >= 0.
double PlaneDistance(const glm::dvec4& clip, int plane)
{
  return plane == 0 ? clip.z + clip.w : clip.w - clip.z;
}

ClipVertex Cut(const ClipVertex& inside, const ClipVertex& outside, int plane)
{
  const double dIn = PlaneDistance(inside.Clip, plane);
  const double dOut = PlaneDistance(outside.Clip, plane);
  // dIn >= 0 > dOut, so the denominator is positive and t lies in [0, 1).
  const double t = dIn / (dIn - dOut);
  ClipVertex v;
  v.Clip = inside.Clip + t * (outside.Clip - inside.Clip);
  v.Depth = inside.Depth + t * (outside.Depth - inside.Depth);
  v.Barycentric = inside.Barycentric + t * (outside.Barycentric - inside.Barycentric);
  return v;
}

// Sutherland-Hodgman against one plane.
int ClipPolygon(const ClipVertex* in, int count, ClipVertex* out, int plane)
{
  int written = 0;
  for (int i = 0; i < count; ++i)
  {
    const ClipVertex& current = in[i];
    const ClipVertex& next = in[(i + 1) % count];
    const bool currentInside = PlaneDistance(current.Clip, plane) >= 0.0;
    const bool nextInside = PlaneDistance(next.Clip, plane) >= 0.0;
    if (currentInside)
    {
      out[written++] = current;
    }
    if (currentInside != nextInside)
    {
      out[written++] = currentInside ? Cut(current, next, plane) : Cut(next, current, plane);
    }
  }
  return written;
}

} // namespace

int ClipTriangleNearFar(const ClipVertex in[3], ClipVertex out[kMaxClippedVertices])
{
  ClipVertex afterNear[4];
  const int nearCount = ClipPolygon(in, 3, afterNear, 0);
  if (nearCount < 3)
  {
    return 0;
  }
  const int farCount = ClipPolygon(afterNear, nearCount, out, 1);
  return farCount < 3 ? 0 : farCount;
}

} // namespace scanshade
