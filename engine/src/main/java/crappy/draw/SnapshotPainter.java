package crappy.draw;

import crappy.dynamics.BodyType;
import crappy.geometry.Aabb;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.world.BodySnapshot;
import crappy.world.ConnectorSnapshot;
import crappy.world.JointSnapshot;
import crappy.world.WorldSnapshot;

/**
 * Draws a {@link WorldSnapshot} through a {@link DebugDraw}: bodies in id order (shape, bounding
 * box, edge normals, velocity and orientation lines, polygon incircles, each layer only when shown),
 * then connectors hued by stretch, then joints. Shapes are coloured by body type; an asleep body is drawn dimmed,
 * so which bodies the engine has stopped simulating shows at a glance. Reads only the immutable
 * snapshot, so it may run on any thread while the world keeps updating.
 */
public final class SnapshotPainter {
    /** World length of drawn edge normals, in metres. */
    private static final double NORMAL_LENGTH = 0.5;

    private SnapshotPainter() {
    }

    public static void paint(WorldSnapshot snapshot, DebugDraw draw) {
        ScreenTransform t = draw.screenTransform();
        for (BodySnapshot body : snapshot.bodies()) {
            paintBody(body, draw, t);
        }
        if (draw.shows(Layer.CONNECTORS)) {
            for (ConnectorSnapshot c : snapshot.connectors()) {
                draw.drawLine(t.screenX(c.anchorAx()), t.screenY(c.anchorAy()), t.screenX(c.anchorBx()),
                        t.screenY(c.anchorBy()), ConnectorHue.rgb(c.stretch()));
            }
        }
        if (draw.shows(Layer.JOINTS)) {
            for (JointSnapshot j : snapshot.joints()) {
                paintJoint(j, draw, t);
            }
        }
    }

    /** Screen radius (pixels) of a hinge's ring and half side of a weld's square. */
    private static final double JOINT_MARK = 4.0;

    private static void paintJoint(JointSnapshot j, DebugDraw draw, ScreenTransform t) {
        double ax = t.screenX(j.anchorAx());
        double ay = t.screenY(j.anchorAy());
        double bx = t.screenX(j.anchorBx());
        double by = t.screenY(j.anchorBy());
        switch (j.kind()) {
            case REVOLUTE -> draw.drawCircle(bx, by, JOINT_MARK, Palette.JOINT);
            case WELD -> draw.drawPolygon(new double[] {bx - JOINT_MARK, bx + JOINT_MARK, bx + JOINT_MARK, bx - JOINT_MARK},
                    new double[] {by - JOINT_MARK, by - JOINT_MARK, by + JOINT_MARK, by + JOINT_MARK}, 4, Palette.JOINT);
            default -> { }
        }
        // the anchors part only when the joint is pulled apart (always, for a distance joint's rod)
        draw.drawLine(ax, ay, bx, by, Palette.JOINT);
    }

    private static void paintBody(BodySnapshot body, DebugDraw draw, ScreenTransform t) {
        Shape shape = body.shape();
        if (draw.shows(Layer.SHAPES)) {
            paintShape(body, shape, draw, t, colour(body));
        }
        if (draw.shows(Layer.AABBS)) {
            Aabb box = body.bounds();
            double[] xs = {t.screenX(box.minX()), t.screenX(box.maxX()), t.screenX(box.maxX()), t.screenX(box.minX())};
            double[] ys = {t.screenY(box.minY()), t.screenY(box.minY()), t.screenY(box.maxY()), t.screenY(box.maxY())};
            draw.drawPolygon(xs, ys, 4, Palette.AABB);
        }
        if (draw.shows(Layer.EDGE_NORMALS) && shape instanceof EdgeShape edge) {
            double mx = 0.5 * (edge.start().x() + edge.end().x());
            double my = 0.5 * (edge.start().y() + edge.end().y());
            double nx = edge.normal().x() * NORMAL_LENGTH;
            double ny = edge.normal().y() * NORMAL_LENGTH;
            line(body, mx, my, mx + nx, my + ny, draw, t, Palette.EDGE_NORMAL);
        }
        if (draw.shows(Layer.INCIRCLES) && shape instanceof PolygonShape polygon) {
            double cx = worldX(body, polygon.centroid().x(), polygon.centroid().y());
            double cy = worldY(body, polygon.centroid().x(), polygon.centroid().y());
            draw.drawCircle(t.screenX(cx), t.screenY(cy), t.screenLength(polygon.incircleRadius()), Palette.INCIRCLE);
        }
        if (draw.shows(Layer.VELOCITIES) && body.type() != BodyType.STATIC) {
            double s = draw.velocityLineSeconds();
            draw.drawLine(t.screenX(body.centerX()), t.screenY(body.centerY()), t.screenX(body.centerX() + body.vx() * s),
                    t.screenY(body.centerY() + body.vy() * s), Palette.VELOCITY);
        }
        if (draw.shows(Layer.ORIENTATIONS)) {
            double len = draw.orientationLineLength();
            draw.drawLine(t.screenX(body.centerX()), t.screenY(body.centerY()),
                    t.screenX(body.centerX() - body.sin() * len), t.screenY(body.centerY() + body.cos() * len),
                    Palette.ORIENTATION);
        }
    }

    private static void paintShape(BodySnapshot body, Shape shape, DebugDraw draw, ScreenTransform t, int rgb) {
        if (shape instanceof CircleShape circle) {
            double cx = worldX(body, circle.center().x(), circle.center().y());
            double cy = worldY(body, circle.center().x(), circle.center().y());
            draw.drawCircle(t.screenX(cx), t.screenY(cy), t.screenLength(circle.radius()), rgb);
        } else if (shape instanceof PolygonShape polygon) {
            int n = polygon.vertexCount();
            double[] xs = new double[n];
            double[] ys = new double[n];
            for (int i = 0; i < n; i++) {
                xs[i] = t.screenX(worldX(body, polygon.vertexX(i), polygon.vertexY(i)));
                ys[i] = t.screenY(worldY(body, polygon.vertexX(i), polygon.vertexY(i)));
            }
            draw.drawPolygon(xs, ys, n, rgb);
        } else if (shape instanceof EdgeShape edge) {
            line(body, edge.start().x(), edge.start().y(), edge.end().x(), edge.end().y(), draw, t, rgb);
        } else if (shape instanceof LineShape seg) {
            line(body, seg.start().x(), seg.start().y(), seg.end().x(), seg.end().y(), draw, t, rgb);
        }
    }

    /** A line between two body-local points. */
    private static void line(BodySnapshot body, double ax, double ay, double bx, double by, DebugDraw draw,
            ScreenTransform t, int rgb) {
        draw.drawLine(t.screenX(worldX(body, ax, ay)), t.screenY(worldY(body, ax, ay)), t.screenX(worldX(body, bx, by)),
                t.screenY(worldY(body, bx, by)), rgb);
    }

    private static double worldX(BodySnapshot body, double lx, double ly) {
        return body.x() + body.cos() * lx - body.sin() * ly;
    }

    private static double worldY(BodySnapshot body, double lx, double ly) {
        return body.y() + body.sin() * lx + body.cos() * ly;
    }

    private static int colour(BodySnapshot body) {
        if (body.intangible()) {
            return Palette.INTANGIBLE;
        }
        if (body.asleep()) {
            return Palette.ASLEEP;
        }
        switch (body.type()) {
            case STATIC:
                return Palette.STATIC;
            case KINEMATIC:
                return Palette.KINEMATIC;
            default:
                return Palette.DYNAMIC;
        }
    }
}
