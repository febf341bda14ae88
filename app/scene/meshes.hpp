// Mesh primitives generated in code: box, cylinder, tube, torus, sphere and lofts through
// cross-section rings. All are closed, with unit outward normals, counter-clockwise front
// faces and one colour per vertex.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "scene/scene.hpp"

namespace gimbal::scene {

using Color = Eigen::Vector3f;

// Concatenates parts into one Mesh, each placed by a transform. Normals are carried by the
// inverse transpose and renormalised, so non-uniform scales (flattened struts) stay lit
// correctly; a mirroring transform flips the winding so front faces stay outward.
class MeshBuilder {
 public:
  void add(const Mesh& part, const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
  const Mesh& mesh() const { return mesh_; }
  Mesh take() { return std::move(mesh_); }

 private:
  Mesh mesh_;
};

// An axis-aligned box centred on the origin with edge lengths `size`.
Mesh makeBox(const Eigen::Vector3f& size, const Color& color);
// A capped cylinder along +z from z = 0 to z = length.
Mesh makeCylinder(float radius, float length, int segments, const Color& color);
// A thick-walled tube along +z from z = 0 to z = length, with annular end faces.
Mesh makeTube(float outerRadius, float innerRadius, float length, int segments, const Color& color);
// A torus around the z axis, its centre circle of radius `majorRadius` in the xy plane.
Mesh makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments,
               const Color& color);
// A sphere centred on the origin, poles on the z axis.
Mesh makeSphere(float radius, int slices, int stacks, const Color& color);

struct LoftPoint {
  Eigen::Vector3f position;
  Color color;
};
using LoftSection = std::vector<LoftPoint>;

// A skin through closed cross-section rings (all with the same number of points, at least
// three, none collapsed to a point), capped at both ends with flat faces. The rings may
// run either way round: the winding is chosen from the first ring and the direction from
// the first ring to the last so that the faces point outward. Side normals are smoothed
// (area-weighted over the adjacent faces).
Mesh makeLoft(const std::vector<LoftSection>& sections);

// Signed volume enclosed by a mesh (divergence theorem): positive when its faces point
// outward.
double signedVolume(const Mesh& mesh);

// The centre of the axis-aligned bounding box of the vertices.
Eigen::Vector3f boundsCenter(const Mesh& mesh);

// Places a unit-length +z primitive (makeCylinder(…, 1, …)) from `from` to `to`, scaled by
// `radiusAlong`/`radiusAcross` across it: the first along `alongHint` made perpendicular to
// the segment (a streamlined strut faces the airflow), the second across both.
Eigen::Affine3f segmentTransform(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                 float radiusAlong, float radiusAcross,
                                 const Eigen::Vector3f& alongHint);

}  // namespace gimbal::scene
