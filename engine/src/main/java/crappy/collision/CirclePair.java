package crappy.collision;

/**
 * The contact of two circles given by their world centres and radii: at most one point, so it is
 * kept in five values rather than a {@link Manifold}, for a caller that writes them straight into
 * its own contact storage (a pile of circles is made of little else). The arithmetic is the one
 * {@link NarrowPhase#collide} uses for two circle shapes, so the values are those of its manifold,
 * bit for bit: normal from A to B, the point midway between the surfaces, feature id 0.
 *
 * <p>Mutable and reused: each {@link #collide} overwrites it.
 */
public final class CirclePair {
    private double normalX;
    private double normalY;
    private double pointX;
    private double pointY;
    private double separation;

    /** True when the circles are within {@code margin} of each other; the values below are then set. */
    public boolean collide(double ax, double ay, double ra, double bx, double by, double rb, double margin) {
        double dx = bx - ax;
        double dy = by - ay;
        double dist2 = dx * dx + dy * dy;
        double reach = ra + rb + margin;
        if (dist2 > reach * reach) {
            return false;
        }
        double dist = Math.sqrt(dist2);
        double nx = 0.0;
        double ny = 1.0; // coincident centres: any direction is as good; up is deterministic
        if (dist > 0.0) {
            nx = dx / dist;
            ny = dy / dist;
        }
        double sep = dist - ra - rb;
        normalX = nx;
        normalY = ny;
        pointX = ax + nx * (ra + 0.5 * sep);
        pointY = ay + ny * (ra + 0.5 * sep);
        separation = sep;
        return true;
    }

    /** Writes the last contact into {@code out} (as one point with feature id 0), or empties it when there was none. */
    void writeTo(boolean touching, Manifold out) {
        out.clear();
        if (touching) {
            out.setNormal(normalX, normalY);
            out.addPoint(pointX, pointY, separation, 0);
        }
    }

    public double normalX() {
        return normalX;
    }

    public double normalY() {
        return normalY;
    }

    public double pointX() {
        return pointX;
    }

    public double pointY() {
        return pointY;
    }

    public double separation() {
        return separation;
    }
}
