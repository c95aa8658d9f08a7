// SPDX-License-Identifier: BSD-3-Clause
// The multi-level gather's walk beyond the near field (Core/MultiLevelRay.h, docs/method.md §3b):
// the cells of the coarse levels of the gather pyramid (Core/GatherPyramid.h), level m from the
// distance its schedule gives it until the ray, beyond the next level's start, enters a new cell
// of the next level; a split cell walked as its children, down to the voxels. The CPU walks the
// same cells in double precision (GatherSchedule::GrazingChord makes both visit the same ones);
// here the walk at hand stays in registers and a descent into a split cell's children keeps the
// walks of the levels above on a stack, one per level, instead of a recursion.
//
// Per level m (0: the voxels) levelSize, levelInverse (a whole cell's edges and their inverses),
// levelExtent (cells per axis, three per level), levelStart (the distance from which rays sample
// it) and levelLayer (its first layer in the coarse textures). In the coarse textures level m's
// cell (x, y, z) of channel c is layer levelLayer[m] + z + c nz_m: coarseDepthTexture holds
// kappa per axis and whether the cell is split (w), coarseRadianceTexture at x = 8 x + octant the
// radiances M of the three faces the octant sees (as the octant texture does for the voxels).

uniform sampler3D coarseDepthTexture;
uniform sampler3D coarseRadianceTexture;
uniform vec3 levelSize[COARSE_LEVELS + 1];
uniform vec3 levelInverse[COARSE_LEVELS + 1];
uniform int levelExtent[3 * (COARSE_LEVELS + 1)];
uniform float levelStart[COARSE_LEVELS + 1];
uniform int levelLayer[COARSE_LEVELS + 1];
uniform float grazingChord; // GatherSchedule::GrazingChord, world units
uniform float onPlane;      // GatherSchedule::OnPlane

const float Never = 1.0e38; // beyond any distance in a grid

ivec3 LevelExtent(int m)
{
  return ivec3(levelExtent[3 * m], levelExtent[3 * m + 1], levelExtent[3 * m + 2]);
}

/// A ray in world coordinates (the grid's corner at 0), with its per-pixel values.
struct CoarseRay
{
  vec3 Origin;
  vec3 Direction;
  vec3 Inverse; // 1 / Direction where it is not 0
  ivec3 Sign;
  vec3 FaceShare;
  int Octant;
};

CoarseRay MakeCoarseRay(ivec3 receiver, vec3 direction, vec3 faceShare, int octant)
{
  CoarseRay ray;
  ray.Origin = (vec3(receiver) + 0.5) * levelSize[0];
  ray.Direction = direction;
  ray.Sign = ivec3(sign(direction));
  ray.Inverse = mix(vec3(Never), 1.0 / direction, notEqual(ray.Sign, ivec3(0)));
  ray.FaceShare = faceShare;
  ray.Octant = octant;
  return ray;
}

/// The cells of edges 1 / inverseSize that hold the point at distance t; on a plane between two
/// cells, the one the ray travels into.
ivec3 CellsAlong(CoarseRay ray, float t, vec3 inverseSize)
{
  vec3 x = (ray.Origin + t * ray.Direction) * inverseSize;
  ivec3 cell = ivec3(floor(x));
  return cell - ivec3(lessThan(ray.Sign, ivec3(0))) * ivec3(equal(vec3(cell), x));
}

/// The distances at which the ray reaches the planes at coordinates `planes`, one per axis
/// (Never along an axis it does not travel).
vec3 Reach(CoarseRay ray, vec3 planes)
{
  return mix(vec3(Never), (planes - ray.Origin) * ray.Inverse, notEqual(ray.Sign, ivec3(0)));
}

/// The planes ahead of the ray of the cells `at` of edges `size`.
vec3 PlanesAhead(CoarseRay ray, ivec3 at, vec3 size)
{
  return vec3(at + ivec3(greaterThan(ray.Sign, ivec3(0)))) * size;
}

/// The distance at which the ray leaves the cell of level m that holds its point at distance t.
float CellExit(CoarseRay ray, int m, float t)
{
  vec3 next =
    Reach(ray, PlanesAhead(ray, CellsAlong(ray, t, levelInverse[m]), levelSize[m]));
  return min(next.x, min(next.y, next.z));
}

/// Where the ray leaves the near field: the boundary of the level-1 cell in which it reaches the
/// distance level 1 starts at.
float NearFieldExit(CoarseRay ray)
{
  return CellExit(ray, 1, levelStart[1]);
}

/// The face shares with which the ray, at distance t on a voxel boundary, enters the next voxel:
/// over the axes whose planes it is on, however round-off orders the crossings of an edge.
vec3 EntryShare(CoarseRay ray, float t)
{
  vec3 x = (ray.Origin + t * ray.Direction) * levelInverse[0];
  bvec3 on = lessThan(abs(x - floor(x + 0.5)), vec3(onPlane));
  bvec3 moving = notEqual(ray.Sign, ivec3(0));
  return EnteredShare(ray.FaceShare, bvec3(on.x && moving.x, on.y && moving.y, on.z && moving.z));
}

/// A 3D DDA through the cells of one level.
struct CellWalk
{
  ivec3 At;   // the cell
  vec3 Next;  // the distance at which the ray leaves it across each axis
  vec3 Delta; // a cell's length along the ray across each axis
};

/// The walk of level m from the cell that holds the ray's point at distance t; false where that
/// lies on the grid's boundary.
bool StartWalk(CoarseRay ray, int m, float t, out CellWalk walk)
{
  walk.At = CellsAlong(ray, t, levelInverse[m]);
  walk.Next = Reach(ray, PlanesAhead(ray, walk.At, levelSize[m]));
  walk.Delta = mix(vec3(Never), levelSize[m] * abs(ray.Inverse), notEqual(ray.Sign, ivec3(0)));
  return all(greaterThanEqual(walk.At, ivec3(0))) && all(lessThan(walk.At, LevelExtent(m)));
}

float WalkExit(CellWalk walk)
{
  return min(walk.Next.x, min(walk.Next.y, walk.Next.z));
}

/// Into the next cell of a level of `extent` cells across the axes whose boundary the ray reaches
/// by `exit` (the planes of an edge or a corner crossed together within a grazing chord); false
/// where it leaves the grid. `intoParent` gets whether the ray enters a new cell of the level
/// above.
bool CrossWalk(CoarseRay ray, ivec3 extent, float exit, inout CellWalk walk, out bool intoParent)
{
  bvec3 crossed = lessThanEqual(walk.Next, vec3(exit));
  ivec3 at = walk.At + ivec3(crossed) * ray.Sign;
  // The first cell of a parent along an axis travelled forwards is even, backwards odd.
  ivec3 first = ivec3(lessThan(ray.Sign, ivec3(1)));
  intoParent = any(bvec3(ivec3(crossed) & ivec3(equal(at & 1, first))));
  walk.At = at;
  walk.Next += mix(vec3(0.0), walk.Delta, crossed);
  return all(greaterThanEqual(at, ivec3(0))) && all(lessThan(at, extent));
}

/// The same ray's walk through the cells of the level above, from where it is.
CellWalk WalkUp(CoarseRay ray, CellWalk walk)
{
  // The parent's boundary ahead is the child's where the child is the parent's far half.
  bvec3 farHalf = equal(walk.At & 1, ivec3(greaterThan(ray.Sign, ivec3(0))));
  walk.Next += mix(walk.Delta, vec3(0.0), farHalf) * vec3(notEqual(ray.Sign, ivec3(0)));
  walk.Delta *= 2.0;
  walk.At >>= 1;
  return walk;
}

/// The texel of cell `at` of level m >= 1 in channel c of the coarse textures (x of the depth
/// texture; the radiance texture's is 8 x + octant).
ivec3 CoarseTexel(int m, ivec3 at, int c)
{
  return ivec3(at.xy, levelLayer[m] + at.z + c * levelExtent[3 * m + 2]);
}

/// What cell `at` of level m >= 1 shows along the ray and its optical depth per unit length, the
/// face shares weighting its three directions (an axis the ray does not cross weighs nothing,
/// even where the cell is opaque along it); `first`: its depth texel of channel 0.
Value CoarseShown(CoarseRay ray, int m, ivec3 at, vec4 first, out Value depth)
{
  bvec3 unused = equal(ray.FaceShare, vec3(0.0));
  Value shown;
  for (int c = 0; c < CHANNELS; ++c)
  {
    ivec3 texel = CoarseTexel(m, at, c);
    vec3 kappa = c == 0 ? first.xyz : texelFetch(coarseDepthTexture, texel, 0).xyz;
    vec3 radiance =
      texelFetch(coarseRadianceTexture, ivec3(8 * texel.x + ray.Octant, texel.yz), 0).xyz;
#if CHANNELS == 3
    depth[c] = dot(ray.FaceShare, mix(kappa, vec3(0.0), unused));
    shown[c] = dot(ray.FaceShare, mix(radiance, vec3(0.0), unused));
#else
    depth = dot(ray.FaceShare, mix(kappa, vec3(0.0), unused));
    shown = dot(ray.FaceShare, mix(radiance, vec3(0.0), unused));
#endif
  }
  return shown;
}

/**
 * Composite the coarse levels into `ray` from distance `from` (a boundary of a level-1 cell, where
 * the near field ends): each coarse cell crossed with chord s attenuates by exp(-s depth) and
 * shows CoarseShown; a voxel inside a split cell composites as the near field's do (CompositeVoxel).
 */
void CompositeCoarse(CoarseRay coarse, float from, inout Ray ray)
{
  // Where the ray leaves the grid: the cells at its far boundaries may cover fewer voxels than a
  // whole cell, so the ray stops there.
  vec3 leaves = Reach(coarse,
    vec3(greaterThan(coarse.Sign, ivec3(0))) * vec3(LevelExtent(0)) * levelSize[0]);
  float leave = min(leaves.x, min(leaves.y, leaves.z));
  // The walk of level m to `end`: the ray's own (m == top, to where it leaves the grid) or one
  // through a split cell's children; the walks of the levels above it, to go on with.
  CellWalk walk;
  float end = leave;
  CellWalk above[COARSE_LEVELS + 1];
  float aboveEnd[COARSE_LEVELS + 1];
  int top = 1;
  int m = 1;
  ivec3 extent = LevelExtent(1);
#if COARSE_LEVELS > 1
  float up = levelStart[2];
#else
  float up = Never;
#endif
  float t = from;
  if (!StartWalk(coarse, 1, t, walk))
  {
    return; // on the grid's boundary
  }
  bool visited = false;   // a cell of the ray's own walk
  bool newParent = false; // entered by it since the last cell visited (CPU: WalkCells)
  for (;;)
  {
    float exit = WalkExit(walk);
    float stop = min(exit, end);
    // A cell the ray only grazes is not composited (GatherSchedule::GrazingChord).
    if (stop - t > grazingChord)
    {
      if (m == top)
      {
        visited = true;
        newParent = false;
      }
      // Level m's cell: kappa of channel 0 and whether it is split.
      vec4 cell =
        m > 0 ? texelFetch(coarseDepthTexture, CoarseTexel(m, walk.At, 0), 0) : vec4(0.0);
      if (cell.w != 0.0)
      {
        CellWalk children;
        if (StartWalk(coarse, m - 1, t, children))
        {
          above[m] = walk;
          aboveEnd[m] = end;
          walk = children;
          end = stop;
          --m;
          extent = LevelExtent(m);
          continue; // its first child
        }
      }
      else
      {
        ++ray.Steps;
        bool blocked;
        if (m == 0)
        {
          blocked = CompositeVoxel(walk.At, coarse.Octant, EntryShare(coarse, t), stop - t, ray);
        }
        else
        {
          Value depth;
          Value shown = CoarseShown(coarse, m, walk.At, cell, depth);
          blocked = CompositeThrough(ExpNegative(depth * (stop - t)), shown, ray);
        }
        if (blocked)
        {
          return;
        }
      }
    }
    t = stop;
    // On to the next cell of level m; a walk through a split cell's children that ends goes on
    // with the split cell's level beyond that cell.
    for (;;)
    {
      exit = WalkExit(walk);
      bool intoParent;
      if (exit < end && CrossWalk(coarse, extent, exit + grazingChord, walk, intoParent))
      {
        newParent = newParent || (m == top && intoParent && visited);
        if (m == top && newParent && t >= up)
        {
          newParent = false;
          ++top;
          m = top;
          walk = WalkUp(coarse, walk);
          extent = LevelExtent(m);
          up = m < COARSE_LEVELS ? levelStart[m + 1] : Never;
        }
        break;
      }
      if (m == top)
      {
        return;
      }
      ++m;
      walk = above[m];
      end = aboveEnd[m];
      extent = LevelExtent(m);
      t = min(WalkExit(walk), end);
    }
  }
}
