package crappy.collision;

/**
 * Contacts with a circle on one side: polygon (or two-sided line) – circle and one-sided edge –
 * circle (circle–circle is {@link CirclePair}). All work on world-space primitives. The normal points from the first
 * shape named to the circle; points lie midway between the two surfaces.
 */
final class CircleContacts {
    /** Feature ids: a polygon face keeps its index; a polygon vertex is VERTEX + index. */
    static final int VERTEX = 256;

    private CircleContacts() {
    }

    /**
     * Polygon (or a segment as a two-vertex polygon: a two-sided line) against a circle. The face
     * of greatest separation decides: if the centre projects onto it, the contact is with the face;
     * otherwise with the nearer of its two vertices (the region test that makes corners round).
     */
    static void polygonCircle(WorldPolygon p, double cx, double cy, double r, double margin, Manifold out) {
        out.clear();
        int best = 0;
        double maxSep = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < p.count; i++) {
            double s = p.nx(i) * (cx - p.x(i)) + p.ny(i) * (cy - p.y(i));
            if (s > r + margin) {
                return;
            }
            if (s > maxSep) {
                maxSep = s;
                best = i;
            }
        }
        int i2 = best + 1 == p.count ? 0 : best + 1;
        double v1x = p.x(best);
        double v1y = p.y(best);
        double v2x = p.x(i2);
        double v2y = p.y(i2);
        if (maxSep > 0.0) {
            double u1 = (cx - v1x) * (v2x - v1x) + (cy - v1y) * (v2y - v1y);
            double u2 = (cx - v2x) * (v1x - v2x) + (cy - v2y) * (v1y - v2y);
            if (u1 <= 0.0) {
                vertexCircle(v1x, v1y, cx, cy, r, margin, VERTEX + best, out);
                return;
            }
            if (u2 <= 0.0) {
                vertexCircle(v2x, v2y, cx, cy, r, margin, VERTEX + i2, out);
                return;
            }
        }
        faceCircle(p.nx(best), p.ny(best), maxSep, cx, cy, r, best, out);
    }

    /**
     * A one-sided edge against a circle. The circle is pushed out along the edge normal while its
     * centre projects onto the edge and lies no more than {@code depth} behind the face; past
     * either end the radius-0 end circle pushes it away from the end point, unless that end is
     * smooth ({@code smoothEnds}, see {@link WorldPolygon#smoothEnds}): there the neighbouring
     * edge's face takes over, and an end contact would be a ghost bump at the seam.
     */
    static void edgeCircle(double sx, double sy, double ex, double ey, double depth, int smoothEnds, double cx,
            double cy, double r, double margin, Manifold out) {
        out.clear();
        double dx = ex - sx;
        double dy = ey - sy;
        double len = Math.sqrt(dx * dx + dy * dy);
        double nx = -dy / len;
        double ny = dx / len;
        double wx = cx - sx;
        double wy = cy - sy;
        double h = nx * wx + ny * wy;
        if (h < -depth || h > r + margin) {
            return;
        }
        double t = (wx * dx + wy * dy) / (len * len);
        boolean smoothStart = (smoothEnds & WorldPolygon.SMOOTH_START) != 0;
        boolean smoothEnd = (smoothEnds & WorldPolygon.SMOOTH_END) != 0;
        if (t < 0.0 || (t == 0.0 && !smoothStart)) {
            if (!smoothStart) {
                endCircle(sx, sy, nx, ny, cx, cy, r, margin, 1, out);
            }
        } else if (t > 1.0 || (t == 1.0 && !smoothEnd)) {
            if (!smoothEnd) {
                endCircle(ex, ey, nx, ny, cx, cy, r, margin, 2, out);
            }
        } else {
            faceCircle(nx, ny, h, cx, cy, r, 0, out);
        }
    }

    private static void faceCircle(double nx, double ny, double h, double cx, double cy, double r, int id,
            Manifold out) {
        double sep = h - r;
        out.setNormal(nx, ny);
        // the face point is c - n·h, the circle's nearest point c - n·r: take the midpoint
        double back = 0.5 * (h + r);
        out.addPoint(cx - nx * back, cy - ny * back, sep, id);
    }

    private static void vertexCircle(double vx, double vy, double cx, double cy, double r, double margin, int id,
            Manifold out) {
        double dx = cx - vx;
        double dy = cy - vy;
        double dist2 = dx * dx + dy * dy;
        if (dist2 > (r + margin) * (r + margin)) {
            return;
        }
        double dist = Math.sqrt(dist2);
        double sep = dist - r;
        out.setNormal(dx / dist, dy / dist); // dist > 0: the centre is outside the polygon here
        out.addPoint(vx + dx / dist * 0.5 * sep, vy + dy / dist * 0.5 * sep, sep, id);
    }

    private static void endCircle(double px, double py, double faceNx, double faceNy, double cx, double cy, double r,
            double margin, int id, Manifold out) {
        double dx = cx - px;
        double dy = cy - py;
        double dist2 = dx * dx + dy * dy;
        if (dist2 > (r + margin) * (r + margin)) {
            return;
        }
        double dist = Math.sqrt(dist2);
        double nx = faceNx;
        double ny = faceNy;
        if (dist > 1e-12 * (1.0 + r)) {
            nx = dx / dist;
            ny = dy / dist;
        }
        double sep = dist - r;
        out.setNormal(nx, ny);
        out.addPoint(px + nx * 0.5 * sep, py + ny * 0.5 * sep, sep, id);
    }
}
