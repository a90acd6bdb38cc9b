package crappy.collision;

/**
 * Contacts between convex polygons (and two-sided lines as two-vertex polygons), and between a
 * one-sided edge and a polygon, by the separating axis test and reference-face clipping.
 *
 * <p>The face of greatest separation over both polygons' normals is the reference face (with a
 * small bias towards A so a resting contact does not flip between equal faces). The other polygon's
 * face most opposed to it is the incident face; clipping the incident face to the reference face's
 * side planes leaves up to two points, each kept if it is within {@code margin} of the reference
 * face. Two points on a face is what lets a box rest on its face instead of its centre.
 */
final class PolygonContacts {
    /** Prefer A's face unless B's separates by this much more: stops resting contacts flickering. */
    static final double REFERENCE_BIAS = 5e-4;
    /** A polygon face may push a body away from an edge only if it does not point into the edge's back. */
    private static final double BACKWARD_LIMIT = -1e-9;

    private final double[] clipX = new double[2];
    private final double[] clipY = new double[2];
    private final int[] clipId = new int[2];
    private int bestFace;

    /**
     * Separation of B from A along A's face normals: the maximum, with its face in {@link #bestFace}.
     * Once a face's running minimum is no more than the best so far, that face cannot win and its
     * remaining vertices are skipped; once a face separates by more than {@code margin} the pair
     * is apart and that face's separation is returned at once (the caller then only checks it
     * against the margin). The chosen face and value are those of the full search.
     */
    private double maxSeparation(WorldPolygon a, WorldPolygon b, double margin) {
        double best = Double.NEGATIVE_INFINITY;
        bestFace = 0;
        for (int i = 0; i < a.count; i++) {
            double min = Double.POSITIVE_INFINITY;
            for (int j = 0; j < b.count; j++) {
                min = Math.min(min, a.nx(i) * (b.x(j) - a.x(i)) + a.ny(i) * (b.y(j) - a.y(i)));
                if (min <= best) {
                    break;
                }
            }
            if (min > best) {
                best = min;
                bestFace = i;
                if (best > margin) {
                    return best;
                }
            }
        }
        return best;
    }

    void polygonPolygon(WorldPolygon a, WorldPolygon b, double margin, Manifold out) {
        out.clear();
        double sepA = maxSeparation(a, b, margin);
        int faceA = bestFace;
        if (sepA > margin) {
            return;
        }
        double sepB = maxSeparation(b, a, margin);
        int faceB = bestFace;
        if (sepB > margin) {
            return;
        }
        if (sepB > sepA + REFERENCE_BIAS) {
            clipAgainst(b, faceB, a, margin, faceB, out);
            out.flip();
        } else {
            clipAgainst(a, faceA, b, margin, faceA, out);
        }
    }

    /**
     * A one-sided edge (world start, end; depth) against polygon B. The edge is solid from its face
     * to {@code depth} behind it; B is pushed out along the edge normal, or, at the edge's ends, by
     * one of B's own faces meeting the end point — never towards the edge's back. Nothing happens
     * once B's centroid is more than {@code depth} behind the face.
     */
    void edgePolygon(WorldPolygon edge, double depth, WorldPolygon b, double margin, Manifold out) {
        out.clear();
        double sx = edge.x(0);
        double sy = edge.y(0);
        double ex = edge.x(1);
        double ey = edge.y(1);
        double nx = edge.nx(1);
        double ny = edge.ny(1);
        if (nx * (b.centroidX - sx) + ny * (b.centroidY - sy) < -depth) {
            return;
        }
        double minN = Double.POSITIVE_INFINITY;
        double maxN = Double.NEGATIVE_INFINITY;
        double tx = ex - sx;
        double ty = ey - sy;
        double len = Math.sqrt(tx * tx + ty * ty);
        tx /= len;
        ty /= len;
        double minT = Double.POSITIVE_INFINITY;
        double maxT = Double.NEGATIVE_INFINITY;
        for (int j = 0; j < b.count; j++) {
            double pn = nx * (b.x(j) - sx) + ny * (b.y(j) - sy);
            double pt = tx * (b.x(j) - sx) + ty * (b.y(j) - sy);
            minN = Math.min(minN, pn);
            maxN = Math.max(maxN, pn);
            minT = Math.min(minT, pt);
            maxT = Math.max(maxT, pt);
        }
        // separating axes of the solid region (the edge swept depth behind itself): face, back, ends
        if (minN > margin || maxN < -depth - margin || maxT < -margin || minT > len + margin) {
            return;
        }
        double bestPolySep = Double.NEGATIVE_INFINITY;
        int bestPolyFace = -1;
        for (int k = 0; k < b.count; k++) {
            double sep = Math.min(segmentSeparation(b, k, sx, sy), segmentSeparation(b, k, ex, ey));
            double sepRegion = Math.min(sep, Math.min(
                    segmentSeparation(b, k, sx - nx * depth, sy - ny * depth),
                    segmentSeparation(b, k, ex - nx * depth, ey - ny * depth)));
            if (sepRegion > margin) {
                return;
            }
            boolean pushesForward = -(b.nx(k) * nx + b.ny(k) * ny) >= BACKWARD_LIMIT;
            if (pushesForward && sep > bestPolySep) {
                bestPolySep = sep;
                bestPolyFace = k;
            }
        }
        if (bestPolyFace >= 0 && bestPolySep > minN + REFERENCE_BIAS) {
            clipAgainst(b, bestPolyFace, edge, margin, bestPolyFace, out);
            dropSmoothEnds(edge.smoothEnds, out);
            if (out.pointCount > 0) {
                out.flip();
                return;
            }
        }
        clipAgainst(edge, 1, b, margin, 1, out);
    }

    /**
     * Removes end contacts at smooth ends (where a neighbouring edge continues the surface): the
     * points that are an edge end itself, not a clip point. A polygon sliding along a floor made of
     * several edges would otherwise catch on each seam.
     */
    private void dropSmoothEnds(int smoothEnds, Manifold out) {
        if (smoothEnds == 0) {
            return;
        }
        int kept = 0;
        for (int i = 0; i < out.pointCount; i++) {
            int vertex = (out.featureId[i] >> 8) & 0x7f;
            boolean clipped = ((out.featureId[i] >> 8) & 0x80) != 0;
            int bit = vertex == 0 ? WorldPolygon.SMOOTH_START : WorldPolygon.SMOOTH_END;
            if (!clipped && (smoothEnds & bit) != 0) {
                continue;
            }
            out.pointX[kept] = out.pointX[i];
            out.pointY[kept] = out.pointY[i];
            out.separation[kept] = out.separation[i];
            out.featureId[kept] = out.featureId[i];
            out.vertexPoint[kept] = out.vertexPoint[i];
            kept++;
        }
        out.pointCount = kept;
    }

    private static double segmentSeparation(WorldPolygon b, int k, double px, double py) {
        return b.nx(k) * (px - b.x(k)) + b.ny(k) * (py - b.y(k));
    }

    /**
     * Clips {@code inc}'s face most opposed to {@code ref}'s face {@code rf} against that face's side
     * planes, and writes the points within {@code margin} with normal = the reference face normal.
     */
    void clipAgainst(WorldPolygon ref, int rf, WorldPolygon inc, double margin, int idBase, Manifold out) {
        out.clear();
        int r2 = rf + 1 == ref.count ? 0 : rf + 1;
        double nx = ref.nx(rf);
        double ny = ref.ny(rf);
        double v1x = ref.x(rf);
        double v1y = ref.y(rf);
        double v2x = ref.x(r2);
        double v2y = ref.y(r2);
        int incFace = 0;
        double minDot = Double.POSITIVE_INFINITY;
        for (int k = 0; k < inc.count; k++) {
            double d = inc.nx(k) * nx + inc.ny(k) * ny;
            if (d < minDot) {
                minDot = d;
                incFace = k;
            }
        }
        int i2 = incFace + 1 == inc.count ? 0 : incFace + 1;
        clipX[0] = inc.x(incFace);
        clipY[0] = inc.y(incFace);
        clipId[0] = incFace;
        clipX[1] = inc.x(i2);
        clipY[1] = inc.y(i2);
        clipId[1] = i2;
        double tx = v2x - v1x;
        double ty = v2y - v1y;
        double len = Math.sqrt(tx * tx + ty * ty);
        tx /= len;
        ty /= len;
        // keep the part with t·p in [t·v1, t·v2]
        if (!clip(-tx, -ty, -(tx * v1x + ty * v1y)) || !clip(tx, ty, tx * v2x + ty * v2y)) {
            return;
        }
        out.setNormal(nx, ny);
        for (int i = 0; i < 2; i++) {
            double sep = nx * (clipX[i] - v1x) + ny * (clipY[i] - v1y);
            if (sep <= margin) {
                int id = idBase | (clipId[i] << 8) | (i << 16);
                out.addPoint(clipX[i] - nx * 0.5 * sep, clipY[i] - ny * 0.5 * sep, sep, id);
                out.vertexPoint[out.pointCount - 1] = (clipId[i] & 0x80) == 0;
            }
        }
    }

    /**
     * Clips the segment (clipX/Y[0], clipX/Y[1]) to the half-plane {@code (px, py)·p <= offset};
     * false when nothing remains. A clipped end takes a new id (marked 0x80) so a warm-started
     * impulse is not carried over from a vertex to a clip point.
     */
    private boolean clip(double px, double py, double offset) {
        double d0 = px * clipX[0] + py * clipY[0] - offset;
        double d1 = px * clipX[1] + py * clipY[1] - offset;
        if (d0 > 0.0 && d1 > 0.0) {
            return false;
        }
        if (d0 > 0.0 || d1 > 0.0) {
            int out = d0 > 0.0 ? 0 : 1;
            double f = d0 / (d0 - d1);
            double ix = clipX[0] + f * (clipX[1] - clipX[0]);
            double iy = clipY[0] + f * (clipY[1] - clipY[0]);
            clipX[out] = ix;
            clipY[out] = iy;
            clipId[out] = clipId[out] | 0x80;
        }
        return true;
    }
}
