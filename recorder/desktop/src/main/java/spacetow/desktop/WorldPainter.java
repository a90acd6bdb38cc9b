package spacetow.desktop;

import crappy.draw.ConnectorHue;
import crappy.draw.ScreenTransform;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
import crappy.world.ConnectorSnapshot;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import spacetow.game.Layer;
import spacetow.game.Phase;
import spacetow.game.Rules;

/**
 * Draws the game's bodies as the player sees them, from the snapshot alone: cave walls as a band of
 * rock behind each edge's solid face, the ship (with a flame while thrusting), the payload, debris
 * and the rope, coloured by stretch as the engine's debug draw colours connectors. The finish line
 * is invisible to the player; the debug overlay shows it.
 */
final class WorldPainter {
    private static final Color ROCK = new Color(0x2a2630);
    private static final Color ROCK_FACE = new Color(0xa89a80);
    private static final Color SHIP_FILL = new Color(0xd6dce6);
    private static final Color SHIP_EDGE = new Color(0x5f708a);
    private static final Color FLAME_OUTER = new Color(0xff8a20);
    private static final Color FLAME_INNER = new Color(0xffe070);
    private static final Color PAYLOAD_FILL = new Color(0xe0902c);
    private static final Color PAYLOAD_EDGE = new Color(0x7a4a10);
    private static final Color DEBRIS = new Color(0x9aa0a8);
    private static final Color OTHER = new Color(0x40c0ff);
    private static final Color NOSE = new Color(0xe04030);
    private static final Color COCKPIT = new Color(0x60d8ff);
    private static final Color ROPE_EDGE = new Color(0, 0, 0, 140);
    private static final Color RANGE_NEAR = new Color(255, 255, 255, 70);
    private static final Color RANGE_IN = new Color(0x70ff90);
    /** The tow range is drawn once the ship is within this many tow ranges of the payload. */
    private static final double RANGE_SHOWN_WITHIN = 2.0;

    /**
     * The ship as drawn, in its own coordinates (nose along +y): a dart inside the collision
     * triangle's extent, narrow at the nose and swept back to two wing tips, so that its heading
     * reads at a glance even when it is small. The collision shape is the triangle of
     * {@link Rules#SHIP_VERTICES}; the debug overlay draws that.
     */
    private static final double[][] HULL = {
        {0.0, 0.34}, {0.09, 0.05}, {0.26, -0.19}, {0.1, -0.12}, {0.06, -0.17},
        {-0.06, -0.17}, {-0.1, -0.12}, {-0.26, -0.19}, {-0.09, 0.05}};
    private static final double[][] NOSE_TIP = {{0.0, 0.34}, {0.045, 0.2}, {-0.045, 0.2}};

    private WorldPainter() {
    }

    /** Paints every body in id order, then connectors. Reads only the frame. */
    static void paint(Graphics2D g, ScreenTransform t, ViewFrame frame, Rock rock) {
        float px = (float) Math.max(1.0, t.screenLength(0.04));
        g.setColor(ROCK);
        g.fill(rock.inView(toView(t)));
        paintTowRange(g, t, frame, px);
        for (BodySnapshot body : frame.world().bodies()) {
            Layer layer = Layer.ofTags(body.tags());
            if (layer == Layer.WALLS) {
                paintWall(g, t, body, px, !rock.covers(body.id()));
            } else if (layer == Layer.SHIP) {
                if (frame.input().thrust() && frame.phase() == Phase.PLAYING && !frame.shipFrozen()) {
                    paintFlame(g, t, body, frame.update());
                }
                paintShip(g, t, body, px);
            } else if (layer == Layer.PAYLOAD) {
                fillShape(g, t, body, PAYLOAD_FILL, PAYLOAD_EDGE, px);
            } else if (layer == Layer.DEBRIS) {
                fillShape(g, t, body, DEBRIS, SHIP_EDGE, px * 0.5f);
            } else if (layer == null) {
                fillShape(g, t, body, null, OTHER, px);
            }
        }
        BasicStroke under = new BasicStroke(Math.max(3.5f, px * 1.6f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
        BasicStroke line = new BasicStroke(Math.max(2.0f, px * 0.9f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
        for (ConnectorSnapshot c : frame.world().connectors()) {
            // A dark edge under the tension colour keeps the line readable over any sky.
            Line2D.Double rope = new Line2D.Double(t.screenX(c.anchorAx()), t.screenY(c.anchorAy()),
                    t.screenX(c.anchorBx()), t.screenY(c.anchorBy()));
            g.setStroke(under);
            g.setColor(ROPE_EDGE);
            g.draw(rope);
            g.setStroke(line);
            g.setColor(new Color(ConnectorHue.rgb(c.stretch())));
            g.draw(rope);
        }
        g.setStroke(new BasicStroke(1.0f));
    }

    /** The affine form of {@code t}: world metres to view pixels, y flipped. */
    static AffineTransform toView(ScreenTransform t) {
        double s = t.pixelsPerMetre();
        return new AffineTransform(s, 0.0, 0.0, -s, 0.5 * t.width() - t.centerX() * s, 0.5 * t.height() + t.centerY() * s);
    }

    /** An edge: the rock band from its face to its depth behind it (unless {@link Rock} drew it), then the face line. */
    private static void paintWall(Graphics2D g, ScreenTransform t, BodySnapshot body, float px, boolean band) {
        Shape shape = body.shape();
        Vec2 a;
        Vec2 b;
        double depth;
        if (shape instanceof EdgeShape edge) {
            a = world(body, edge.start());
            b = world(body, edge.end());
            depth = Math.max(edge.depth(), 0.3);
        } else if (shape instanceof LineShape line) {
            a = world(body, line.start());
            b = world(body, line.end());
            depth = 0.0;
        } else {
            fillShape(g, t, body, ROCK, ROCK_FACE, px);
            return;
        }
        if (band && depth > 0.0) {
            // The face looks along (b - a) rotated anticlockwise, so the rock is on the other side.
            Vec2 back = b.minus(a).perp().normalized().times(-depth);
            Path2D.Double quad = new Path2D.Double();
            quad.moveTo(t.screenX(a.x()), t.screenY(a.y()));
            quad.lineTo(t.screenX(b.x()), t.screenY(b.y()));
            quad.lineTo(t.screenX(b.x() + back.x()), t.screenY(b.y() + back.y()));
            quad.lineTo(t.screenX(a.x() + back.x()), t.screenY(a.y() + back.y()));
            quad.closePath();
            g.setColor(ROCK);
            g.fill(quad);
        }
        g.setColor(ROCK_FACE);
        g.setStroke(new BasicStroke(Math.max(1.5f, px), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new Line2D.Double(t.screenX(a.x()), t.screenY(a.y()), t.screenX(b.x()), t.screenY(b.y())));
        g.setStroke(new BasicStroke(1.0f));
    }

    /** The hull, its red nose and the cockpit. */
    private static void paintShip(Graphics2D g, ScreenTransform t, BodySnapshot ship, float px) {
        Path2D.Double hull = local(t, ship, HULL);
        g.setColor(SHIP_FILL);
        g.fill(hull);
        g.setColor(NOSE);
        g.fill(local(t, ship, NOSE_TIP));
        g.setColor(SHIP_EDGE);
        g.setStroke(new BasicStroke(Math.max(1.0f, px * 0.6f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(hull);
        g.setStroke(new BasicStroke(1.0f));
        Vec2 c = world(ship, new Vec2(0.0, 0.0));
        double r = Math.max(1.5, t.screenLength(0.05));
        g.setColor(COCKPIT);
        g.fill(new Ellipse2D.Double(t.screenX(c.x()) - r, t.screenY(c.y()) - r, 2 * r, 2 * r));
    }

    /**
     * The tow range as a ring around the payload while the ship is near and not towing: faint when
     * out of range, green (with a dotted line from the ship's tow anchor) when Space would attach.
     */
    private static void paintTowRange(Graphics2D g, ScreenTransform t, ViewFrame frame, float px) {
        if (frame.phase() != Phase.PLAYING || frame.towing()) {
            return;
        }
        BodySnapshot ship = null;
        BodySnapshot payload = null;
        for (BodySnapshot body : frame.world().bodies()) {
            Layer layer = Layer.ofTags(body.tags());
            if (layer == Layer.SHIP) {
                ship = body;
            } else if (layer == Layer.PAYLOAD) {
                payload = body;
            }
        }
        if (ship == null || payload == null) {
            return;
        }
        Vec2 anchor = world(ship, Rules.TOW_ANCHOR);
        Vec2 centre = payload.centerOfMass();
        if (anchor.distance(centre) > RANGE_SHOWN_WITHIN * Rules.TOW_RANGE) {
            return;
        }
        double r = t.screenLength(Rules.TOW_RANGE);
        float dash = Math.max(3.0f, px * 2.0f);
        g.setStroke(new BasicStroke(Math.max(1.0f, px * 0.5f), BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 10.0f,
                new float[] {dash, dash}, 0.0f));
        g.setColor(frame.towInRange() ? RANGE_IN : RANGE_NEAR);
        g.draw(new Ellipse2D.Double(t.screenX(centre.x()) - r, t.screenY(centre.y()) - r, 2 * r, 2 * r));
        if (frame.towInRange()) {
            g.draw(new Line2D.Double(t.screenX(anchor.x()), t.screenY(anchor.y()), t.screenX(centre.x()),
                    t.screenY(centre.y())));
        }
        g.setStroke(new BasicStroke(1.0f));
    }

    /** A closed path through body-local points. */
    private static Path2D.Double local(ScreenTransform t, BodySnapshot body, double[][] points) {
        Path2D.Double p = new Path2D.Double();
        for (int i = 0; i < points.length; i++) {
            Vec2 v = world(body, new Vec2(points[i][0], points[i][1]));
            if (i == 0) {
                p.moveTo(t.screenX(v.x()), t.screenY(v.y()));
            } else {
                p.lineTo(t.screenX(v.x()), t.screenY(v.y()));
            }
        }
        p.closePath();
        return p;
    }

    /** A flickering flame out of the ship's tail (local −y), longer on alternate updates. */
    private static void paintFlame(Graphics2D g, ScreenTransform t, BodySnapshot ship, long update) {
        // Short enough that a tow line hanging straight behind the ship shows beyond it.
        double length = (update & 1L) == 0 ? 0.36 : 0.28;
        Path2D.Double outer = flame(t, ship, 0.12, length);
        Path2D.Double inner = flame(t, ship, 0.06, length * 0.6);
        g.setColor(FLAME_OUTER);
        g.fill(outer);
        g.setColor(FLAME_INNER);
        g.fill(inner);
    }

    private static Path2D.Double flame(ScreenTransform t, BodySnapshot ship, double halfWidth, double length) {
        Vec2 left = world(ship, new Vec2(-halfWidth, -0.16));
        Vec2 right = world(ship, new Vec2(halfWidth, -0.16));
        Vec2 tip = world(ship, new Vec2(0.0, -0.16 - length));
        Path2D.Double p = new Path2D.Double();
        p.moveTo(t.screenX(left.x()), t.screenY(left.y()));
        p.lineTo(t.screenX(tip.x()), t.screenY(tip.y()));
        p.lineTo(t.screenX(right.x()), t.screenY(right.y()));
        p.closePath();
        return p;
    }

    /** Polygon or circle, filled (when {@code fill} is not null) and outlined. */
    private static void fillShape(Graphics2D g, ScreenTransform t, BodySnapshot body, Color fill, Color edge, float px) {
        java.awt.Shape outline = outline(t, body);
        if (outline == null) {
            return;
        }
        if (fill != null) {
            g.setColor(fill);
            g.fill(outline);
        }
        g.setColor(edge);
        g.setStroke(new BasicStroke(Math.max(1.0f, px * 0.6f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(outline);
        g.setStroke(new BasicStroke(1.0f));
    }

    private static java.awt.Shape outline(ScreenTransform t, BodySnapshot body) {
        Shape shape = body.shape();
        if (shape instanceof PolygonShape polygon) {
            double[][] vertices = new double[polygon.vertexCount()][];
            for (int i = 0; i < vertices.length; i++) {
                vertices[i] = new double[] {polygon.vertexX(i), polygon.vertexY(i)};
            }
            return local(t, body, vertices);
        }
        if (shape instanceof CircleShape circle) {
            Vec2 c = world(body, circle.center());
            double r = t.screenLength(circle.radius());
            return new Ellipse2D.Double(t.screenX(c.x()) - r, t.screenY(c.y()) - r, 2 * r, 2 * r);
        }
        if (shape instanceof EdgeShape edge) {
            Vec2 a = world(body, edge.start());
            Vec2 b = world(body, edge.end());
            return new Line2D.Double(t.screenX(a.x()), t.screenY(a.y()), t.screenX(b.x()), t.screenY(b.y()));
        }
        if (shape instanceof LineShape line) {
            Vec2 a = world(body, line.start());
            Vec2 b = world(body, line.end());
            return new Line2D.Double(t.screenX(a.x()), t.screenY(a.y()), t.screenX(b.x()), t.screenY(b.y()));
        }
        return null;
    }

    /** A body-local point in world coordinates, with the rotation the snapshot holds. */
    private static Vec2 world(BodySnapshot body, Vec2 local) {
        return new Vec2(body.x() + body.cos() * local.x() - body.sin() * local.y(),
                body.y() + body.sin() * local.x() + body.cos() * local.y());
    }
}
