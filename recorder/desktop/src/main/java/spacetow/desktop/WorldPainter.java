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

    private WorldPainter() {
    }

    /** Paints every body in id order, then connectors. Reads only the frame. */
    static void paint(Graphics2D g, ScreenTransform t, ViewFrame frame, Rock rock) {
        float px = (float) Math.max(1.0, t.screenLength(0.04));
        g.setColor(ROCK);
        g.fill(rock.inView(toView(t)));
        for (BodySnapshot body : frame.world().bodies()) {
            Layer layer = Layer.ofTags(body.tags());
            if (layer == Layer.WALLS) {
                paintWall(g, t, body, px, !rock.covers(body.id()));
            } else if (layer == Layer.SHIP) {
                if (frame.input().thrust() && frame.phase() == Phase.PLAYING && !frame.shipFrozen()) {
                    paintFlame(g, t, body, frame.update());
                }
                fillShape(g, t, body, SHIP_FILL, SHIP_EDGE, px);
            } else if (layer == Layer.PAYLOAD) {
                fillShape(g, t, body, PAYLOAD_FILL, PAYLOAD_EDGE, px);
            } else if (layer == Layer.DEBRIS) {
                fillShape(g, t, body, DEBRIS, SHIP_EDGE, px * 0.5f);
            } else if (layer == null) {
                fillShape(g, t, body, null, OTHER, px);
            }
        }
        g.setStroke(new BasicStroke(Math.max(1.5f, px * 0.8f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (ConnectorSnapshot c : frame.world().connectors()) {
            g.setColor(new Color(ConnectorHue.rgb(c.stretch())));
            g.draw(new Line2D.Double(t.screenX(c.anchorAx()), t.screenY(c.anchorAy()), t.screenX(c.anchorBx()),
                    t.screenY(c.anchorBy())));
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

    /** A flickering flame out of the ship's tail (local −y), longer on alternate updates. */
    private static void paintFlame(Graphics2D g, ScreenTransform t, BodySnapshot ship, long update) {
        double length = (update & 1L) == 0 ? 0.55 : 0.42;
        Path2D.Double outer = flame(t, ship, 0.12, length);
        Path2D.Double inner = flame(t, ship, 0.06, length * 0.6);
        g.setColor(FLAME_OUTER);
        g.fill(outer);
        g.setColor(FLAME_INNER);
        g.fill(inner);
    }

    private static Path2D.Double flame(ScreenTransform t, BodySnapshot ship, double halfWidth, double length) {
        Vec2 left = world(ship, new Vec2(-halfWidth, -0.15));
        Vec2 right = world(ship, new Vec2(halfWidth, -0.15));
        Vec2 tip = world(ship, new Vec2(0.0, -0.15 - length));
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
            Path2D.Double p = new Path2D.Double();
            for (int i = 0; i < polygon.vertexCount(); i++) {
                Vec2 v = world(body, new Vec2(polygon.vertexX(i), polygon.vertexY(i)));
                if (i == 0) {
                    p.moveTo(t.screenX(v.x()), t.screenY(v.y()));
                } else {
                    p.lineTo(t.screenX(v.x()), t.screenY(v.y()));
                }
            }
            p.closePath();
            return p;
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
