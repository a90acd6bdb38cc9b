package crappy.collision;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Transform;

/**
 * Contact manifolds for every pair of shape kinds. Reads two shapes at their body transforms and
 * a speculative margin; writes a {@link Manifold} whose normal points from the first shape to the
 * second, with every point whose separation is at most {@code margin} (a positive margin reports
 * contacts before they touch, which is what lets the solver stop fast bodies in time).
 *
 * <p>Edges collide only from their normal side (and within their depth behind it) plus their end
 * points; lines from both sides. Edge and line against edge or line is an end-point contact: each
 * end of one segment is tested as a point against the other and the deepest one is kept (walls
 * meant as static geometry; two walls crossing in their middles do not collide).
 *
 * <p>One instance per world: it keeps scratch buffers, so calls allocate nothing in steady state.
 */
public final class NarrowPhase {
    private final PolygonContacts polygons = new PolygonContacts();
    private final Manifold scratch = new Manifold();
    private final CirclePair circles = new CirclePair();
    /** Feature ids of a segment's end points met by a polygon beyond the segment's end: apart from faces and vertices (256+). */
    private static final int END_POINT = 512;

    private final Pose poseA = new Pose();
    private final Pose poseB = new Pose();
    /** B's pose when a caller passes one pose object for both shapes: each pose keeps one placed shape. */
    private final Pose sharedB = new Pose();

    /** Convenience form taking immutable transforms (tests, tools); allocation-free callers use {@link Pose}. */
    public void collide(Shape a, Transform ta, Shape b, Transform tb, double margin, Manifold out) {
        collide(a, poseA.set(ta), b, poseB.set(tb), margin, out);
    }

    public void collide(Shape a, Pose ta, Shape b, Pose tb, double margin, Manifold out) {
        collide(a, ta, 0, b, tb, 0, margin, out);
    }

    /**
     * As {@link #collide(Shape, Pose, Shape, Pose, double, Manifold)}, with smooth-end flags for
     * edges: bit 1 = the start meets a neighbouring edge that continues the surface flat or
     * concavely, bit 2 = the same for the end (see {@link SmoothEnds}). No end contact is made at
     * a smooth end, so bodies slide over seams between edges without catching. Ignored for other
     * shapes.
     */
    public void collide(Shape a, Pose ta, int smoothA, Shape b, Pose tbGiven, int smoothB, double margin,
            Manifold out) {
        if (a instanceof CircleShape ca && b instanceof CircleShape cb) {
            // the pair a pile of circles is made of, taken before the general dispatch by rank
            circleCircle(ca, ta, cb, tbGiven, margin, out);
            return;
        }
        Pose tb = tbGiven == ta ? sharedB.set(ta.x, ta.y, ta.cos, ta.sin) : tbGiven;
        if (rank(a) > rank(b)) {
            collideOrdered(b, tb, smoothB, a, ta, smoothA, margin, out);
            out.flip();
        } else {
            collideOrdered(a, ta, smoothA, b, tb, smoothB, margin, out);
        }
    }

    private void circleCircle(CircleShape a, Pose ta, CircleShape b, Pose tb, double margin, Manifold out) {
        double ax = ta.worldX(a.center().x(), a.center().y());
        double ay = ta.worldY(a.center().x(), a.center().y());
        double bx = tb.worldX(b.center().x(), b.center().y());
        double by = tb.worldY(b.center().x(), b.center().y());
        circles.writeTo(circles.collide(ax, ay, a.radius(), bx, by, b.radius(), margin), out);
    }

    /** Circle < polygon < edge < line: each routine takes its shapes in this order. */
    private static int rank(Shape s) {
        if (s instanceof CircleShape) {
            return 0;
        }
        if (s instanceof PolygonShape) {
            return 1;
        }
        return s instanceof EdgeShape ? 2 : 3;
    }

    private void collideOrdered(Shape a, Pose ta, int smoothA, Shape b, Pose tb, int smoothB, double margin,
            Manifold out) {
        if (a instanceof CircleShape ca) {
            double cx = ta.worldX(ca.center().x(), ca.center().y());
            double cy = ta.worldY(ca.center().x(), ca.center().y());
            circleAgainst(cx, cy, ca.radius(), b, tb, smoothB, margin, out);
        } else if (a instanceof PolygonShape pa) {
            WorldPolygon polyA = ta.polygon(pa);
            if (b instanceof PolygonShape pb) {
                polygons.polygonPolygon(polyA, tb.polygon(pb), margin, out);
            } else if (b instanceof EdgeShape eb) {
                WorldPolygon polyB = tb.segment(eb, eb.start(), eb.end(), smoothB);
                polygons.edgePolygon(polyB, eb.depth(), polyA, margin, out);
                out.flip();
                if (inFrontOf(polyB, polyA)) {
                    segmentEndsIfNothing(polyA, polyB, margin, out);
                }
            } else {
                LineShape lb = (LineShape) b;
                WorldPolygon polyB = tb.segment(lb, lb.start(), lb.end(), 0);
                polygons.polygonPolygon(polyA, polyB, margin, out);
                segmentEndsIfNothing(polyA, polyB, margin, out);
            }
        } else {
            segmentSegment(a, ta, smoothA, b, tb, smoothB, margin, out);
        }
    }

    /** Circle (world centre, radius) as shape A against B, not a circle; the normal points from the circle to B. */
    private void circleAgainst(double cx, double cy, double r, Shape b, Pose tb, int smoothB, double margin,
            Manifold out) {
        if (b instanceof PolygonShape pb) {
            CircleContacts.polygonCircle(tb.polygon(pb), cx, cy, r, margin, out);
        } else if (b instanceof EdgeShape eb) {
            WorldPolygon polyB = tb.segment(eb, eb.start(), eb.end(), smoothB);
            CircleContacts.edgeCircle(polyB.x(0), polyB.y(0), polyB.x(1), polyB.y(1), eb.depth(), smoothB, cx, cy,
                    r, margin, out);
        } else {
            LineShape lb = (LineShape) b;
            CircleContacts.polygonCircle(tb.segment(lb, lb.start(), lb.end(), 0), cx, cy, r, margin, out);
        }
        out.flip();
    }

    /** Edge or line A against edge or line B: the deepest end-point contact, one point. */
    private void segmentSegment(Shape a, Pose ta, int smoothA, Shape b, Pose tb, int smoothB, double margin,
            Manifold out) {
        WorldPolygon polyA = segment(a, ta, smoothA);
        WorldPolygon polyB = segment(b, tb, smoothB);
        out.clear();
        for (int end = 0; end < 2; end++) {
            pointAgainst(polyA, a, polyB.x(end), polyB.y(end), margin, scratch);
            keepDeeper(scratch, false, 4 + end, out);
            pointAgainst(polyB, b, polyA.x(end), polyA.y(end), margin, scratch);
            keepDeeper(scratch, true, 6 + end, out);
        }
    }

    private static WorldPolygon segment(Shape s, Pose t, int smoothEnds) {
        if (s instanceof EdgeShape e) {
            return t.segment(e, e.start(), e.end(), smoothEnds);
        }
        LineShape l = (LineShape) s;
        return t.segment(l, l.start(), l.end(), smoothEnds);
    }

    /** A radius-0 point against a segment shape (edge rules or line rules). */
    private static void pointAgainst(WorldPolygon seg, Shape s, double px, double py, double margin, Manifold out) {
        if (s instanceof EdgeShape e) {
            CircleContacts.edgeCircle(seg.x(0), seg.y(0), seg.x(1), seg.y(1), e.depth(), seg.smoothEnds, px, py, 0.0,
                    margin, out);
        } else {
            CircleContacts.polygonCircle(seg, px, py, 0.0, margin, out);
        }
    }

    /**
     * Polygon A beyond an end of segment B: face clipping finds no point when A's faces and B's
     * face do not overlap side-on, yet A may still be within the speculative margin of B's end
     * point, and a polygon travelling hundreds of its sizes per iteration can reach the segment
     * from beyond its end in one iteration (it would pass straight through otherwise). The nearer end
     * point as a radius-0 circle against A then gives the contact, as circles get it; the normal
     * points from A to B. Does nothing when the faces already gave a point, and skips smooth ends
     * (where a neighbouring edge's face takes over, as elsewhere).
     */
    private void segmentEndsIfNothing(WorldPolygon poly, WorldPolygon seg, double margin, Manifold out) {
        if (out.pointCount > 0) {
            return;
        }
        for (int end = 0; end < 2; end++) {
            int smooth = end == 0 ? WorldPolygon.SMOOTH_START : WorldPolygon.SMOOTH_END;
            if ((seg.smoothEnds & smooth) != 0) {
                continue; // a neighbouring edge continues the surface there: its face holds the polygon
            }
            CircleContacts.polygonCircle(poly, seg.x(end), seg.y(end), 0.0, margin, scratch);
            keepDeeper(scratch, false, END_POINT + end, out);
        }
    }

    /** Whether polygon p's centroid is on the solid face's side of edge e's line (a one-way edge ignores the rest). */
    private static boolean inFrontOf(WorldPolygon e, WorldPolygon p) {
        return e.nx(1) * (p.centroidX - e.x(0)) + e.ny(1) * (p.centroidY - e.y(0)) >= 0.0;
    }

    private static void keepDeeper(Manifold candidate, boolean flip, int id, Manifold out) {
        if (candidate.pointCount == 0) {
            return;
        }
        if (out.pointCount > 0 && !(candidate.separation[0] < out.separation[0])) {
            return;
        }
        double sign = flip ? -1.0 : 1.0;
        out.clear();
        out.setNormal(sign * candidate.normalX, sign * candidate.normalY);
        out.addPoint(candidate.pointX[0], candidate.pointY[0], candidate.separation[0], id);
    }
}
