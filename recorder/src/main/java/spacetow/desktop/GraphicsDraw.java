package spacetow.desktop;

import crappy.draw.DebugDraw;
import crappy.draw.Layer;
import crappy.draw.ScreenTransform;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.util.EnumSet;
import java.util.Set;

/**
 * The engine's {@link DebugDraw} onto a Swing {@link Graphics2D} already translated to the view,
 * showing only the chosen layers. This is the debug overlay: the engine's own painter decides what
 * each layer looks like (AABBs white, normals grey, velocities red, orientations blue, incircles,
 * rope hued by stretch).
 */
final class GraphicsDraw implements DebugDraw {
    /** What the overlay shows: everything the engine can draw. */
    static final Set<Layer> OVERLAY = EnumSet.allOf(Layer.class);

    private final Graphics2D g;
    private final ScreenTransform transform;
    private final Set<Layer> layers;

    GraphicsDraw(Graphics2D g, ScreenTransform transform, Set<Layer> layers) {
        this.g = g;
        this.transform = transform;
        this.layers = EnumSet.copyOf(layers);
    }

    @Override
    public ScreenTransform screenTransform() {
        return transform;
    }

    @Override
    public boolean shows(Layer layer) {
        return layers.contains(layer);
    }

    @Override
    public void drawLine(double x1, double y1, double x2, double y2, int rgb) {
        g.setColor(new Color(rgb));
        g.draw(new Line2D.Double(x1, y1, x2, y2));
    }

    @Override
    public void drawCircle(double cx, double cy, double radius, int rgb) {
        g.setColor(new Color(rgb));
        g.draw(new Ellipse2D.Double(cx - radius, cy - radius, 2 * radius, 2 * radius));
    }

    @Override
    public void drawPolygon(double[] xs, double[] ys, int count, int rgb) {
        if (count < 2) {
            return;
        }
        Path2D.Double path = new Path2D.Double();
        path.moveTo(xs[0], ys[0]);
        for (int i = 1; i < count; i++) {
            path.lineTo(xs[i], ys[i]);
        }
        path.closePath();
        g.setColor(new Color(rgb));
        g.draw(path);
    }
}
