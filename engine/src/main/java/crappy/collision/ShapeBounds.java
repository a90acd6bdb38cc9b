package crappy.collision;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;

/**
 * World bounds of a shape at a {@link Pose}, grown by a margin, written straight into an
 * {@link AabbSet}: the per-iteration form of {@link Shape#bounds}, without allocating. The two
 * must agree (tested).
 */
public final class ShapeBounds {
    private ShapeBounds() {
    }

    /** A circle of {@code radius} whose centre is at world (cx, cy): the bounds {@link #add} gives it. */
    public static void addCircle(AabbSet set, int id, double cx, double cy, double radius, double grow) {
        double r = radius + grow;
        set.add(id, cx - r, cy - r, cx + r, cy + r);
    }

    public static void add(AabbSet set, int id, Shape shape, Pose pose, double grow) {
        if (shape instanceof CircleShape c) {
            addCircle(set, id, pose.worldX(c.center().x(), c.center().y()), pose.worldY(c.center().x(), c.center().y()),
                    c.radius(), grow);
        } else if (shape instanceof PolygonShape p) {
            double minX = Double.POSITIVE_INFINITY;
            double minY = Double.POSITIVE_INFINITY;
            double maxX = Double.NEGATIVE_INFINITY;
            double maxY = Double.NEGATIVE_INFINITY;
            for (int i = 0; i < p.vertexCount(); i++) {
                double wx = pose.worldX(p.vertexX(i), p.vertexY(i));
                double wy = pose.worldY(p.vertexX(i), p.vertexY(i));
                minX = Math.min(minX, wx);
                minY = Math.min(minY, wy);
                maxX = Math.max(maxX, wx);
                maxY = Math.max(maxY, wy);
            }
            set.add(id, minX - grow, minY - grow, maxX + grow, maxY + grow);
        } else if (shape instanceof EdgeShape e) {
            double ax = pose.worldX(e.start().x(), e.start().y());
            double ay = pose.worldY(e.start().x(), e.start().y());
            double bx = pose.worldX(e.end().x(), e.end().y());
            double by = pose.worldY(e.end().x(), e.end().y());
            double dx = bx - ax;
            double dy = by - ay;
            double len = Math.sqrt(dx * dx + dy * dy);
            // the region behind the face: -normal · depth, normal = direction turned anticlockwise
            double backX = dy / len * e.depth();
            double backY = -dx / len * e.depth();
            double minX = Math.min(Math.min(ax, bx), Math.min(ax, bx) + backX);
            double maxX = Math.max(Math.max(ax, bx), Math.max(ax, bx) + backX);
            double minY = Math.min(Math.min(ay, by), Math.min(ay, by) + backY);
            double maxY = Math.max(Math.max(ay, by), Math.max(ay, by) + backY);
            set.add(id, minX - grow, minY - grow, maxX + grow, maxY + grow);
        } else {
            LineShape l = (LineShape) shape;
            double ax = pose.worldX(l.start().x(), l.start().y());
            double ay = pose.worldY(l.start().x(), l.start().y());
            double bx = pose.worldX(l.end().x(), l.end().y());
            double by = pose.worldY(l.end().x(), l.end().y());
            set.add(id, Math.min(ax, bx) - grow, Math.min(ay, by) - grow, Math.max(ax, bx) + grow,
                    Math.max(ay, by) + grow);
        }
    }
}
