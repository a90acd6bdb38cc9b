package spacetow.desktop;

import crappy.geometry.Aabb;
import crappy.geometry.EdgeShape;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
import crappy.world.WorldSnapshot;
import java.awt.geom.AffineTransform;
import java.awt.geom.Area;
import java.awt.geom.Path2D;
import java.util.ArrayList;
import java.util.List;
import spacetow.game.Layer;

/**
 * The solid rock of a level, in world coordinates, worked out from its wall edges: edges that join
 * end to start form loops, and since an edge's solid face looks to its left, a loop wound
 * anticlockwise is a cave (rock all around it) and one wound clockwise is a rock island. Edges that
 * form no loop are left to {@link WorldPainter}'s per-edge bands.
 */
final class Rock {
    /** How far the rock extends beyond the level, so the view never shows its outer edge. */
    private static final double MARGIN = 40.0;

    private final Area area;
    private final boolean[] inLoop;

    private Rock(Area area, boolean[] inLoop) {
        this.area = area;
        this.inLoop = inLoop;
    }

    /** The rock of the walls in {@code world}, the static wall edges taken in id order. */
    static Rock of(WorldSnapshot world, Aabb bounds) {
        List<BodySnapshot> edges = new ArrayList<>();
        for (BodySnapshot b : world.bodies()) {
            if (Layer.ofTags(b.tags()) == Layer.WALLS && b.shape() instanceof EdgeShape) {
                edges.add(b);
            }
        }
        boolean[] used = new boolean[edges.size()];
        Area caves = new Area();
        Area islands = new Area();
        for (int first = 0; first < edges.size(); first++) {
            if (used[first]) {
                continue;
            }
            List<Integer> loop = loopFrom(first, edges, used);
            if (loop == null) {
                continue;
            }
            Path2D.Double path = new Path2D.Double();
            double twiceArea = 0.0;
            for (int i = 0; i < loop.size(); i++) {
                Vec2 a = start(edges.get(loop.get(i)));
                Vec2 b = end(edges.get(loop.get(i)));
                if (i == 0) {
                    path.moveTo(a.x(), a.y());
                }
                path.lineTo(b.x(), b.y());
                twiceArea += a.x() * b.y() - b.x() * a.y();
                used[loop.get(i)] = true;
            }
            path.closePath();
            (twiceArea > 0.0 ? caves : islands).add(new Area(path));
        }
        Area rock = new Area();
        if (!caves.isEmpty()) {
            rock.add(new Area(new java.awt.geom.Rectangle2D.Double(bounds.minX() - MARGIN, bounds.minY() - MARGIN,
                    bounds.width() + 2 * MARGIN, bounds.height() + 2 * MARGIN)));
            rock.subtract(caves);
        }
        rock.add(islands);
        boolean[] inLoop = new boolean[world.bodies().isEmpty() ? 0 : world.bodies().get(world.bodies().size() - 1).id() + 1];
        for (int i = 0; i < edges.size(); i++) {
            if (used[i] && edges.get(i).id() < inLoop.length) {
                inLoop[edges.get(i).id()] = true;
            }
        }
        return new Rock(rock, inLoop);
    }

    /** The edges from {@code first} following end to start back to it, or null when they do not close. */
    private static List<Integer> loopFrom(int first, List<BodySnapshot> edges, boolean[] used) {
        List<Integer> loop = new ArrayList<>();
        int at = first;
        while (loop.size() <= edges.size()) {
            loop.add(at);
            Vec2 end = end(edges.get(at));
            if (sameCorner(end, start(edges.get(first)))) {
                return loop;
            }
            int next = -1;
            for (int j = 0; j < edges.size(); j++) {
                if (!used[j] && !loop.contains(j) && sameCorner(start(edges.get(j)), end)) {
                    next = j;
                    break;
                }
            }
            if (next < 0) {
                return null;
            }
            at = next;
        }
        return null;
    }

    /** True when body {@code id} is an edge of a closed loop (drawn as part of this rock). */
    boolean covers(int id) {
        return id >= 0 && id < inLoop.length && inLoop[id];
    }

    /** The rock in view pixels for the world-to-view mapping {@code toView}. */
    java.awt.Shape inView(AffineTransform toView) {
        return area.createTransformedArea(toView);
    }

    private static Vec2 start(BodySnapshot b) {
        return world(b, ((EdgeShape) b.shape()).start());
    }

    private static Vec2 end(BodySnapshot b) {
        return world(b, ((EdgeShape) b.shape()).end());
    }

    private static Vec2 world(BodySnapshot b, Vec2 local) {
        return new Vec2(b.x() + b.cos() * local.x() - b.sin() * local.y(), b.y() + b.sin() * local.x() + b.cos() * local.y());
    }

    /** Chain corners are shared points; a nanometre of slack only absorbs the rotation of a body's pose. Drawing only. */
    private static boolean sameCorner(Vec2 a, Vec2 b) {
        return Math.abs(a.x() - b.x()) <= 1e-9 && Math.abs(a.y() - b.y()) <= 1e-9;
    }
}
