package spacetow.desktop.draw;

import crappy.draw.DebugDraw;
import crappy.draw.Layer;
import crappy.draw.Palette;
import crappy.draw.ScreenTransform;
import crappy.draw.SnapshotPainter;
import crappy.world.WorldSnapshot;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.EnumSet;
import java.util.Set;
import javax.imageio.ImageIO;

/**
 * A {@link DebugDraw} into an off-screen {@link BufferedImage}: works headless (no display needed),
 * for tests, thumbnails and trace viewers. Anti-aliasing is off so pixel colours are exact.
 */
public final class ImageDebugDraw implements DebugDraw {
    private final BufferedImage image;
    private final Graphics2D g;
    private final Graphics2DDebugDraw strokes;

    /** Draws every layer. */
    public ImageDebugDraw(ScreenTransform transform) {
        this(transform, EnumSet.allOf(Layer.class));
    }

    public ImageDebugDraw(ScreenTransform transform, Set<Layer> layers) {
        if (transform == null) {
            throw new IllegalArgumentException("screen transform must not be null");
        }
        this.image = new BufferedImage(transform.width(), transform.height(), BufferedImage.TYPE_INT_RGB);
        this.g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setStroke(new BasicStroke(1.0f));
        this.strokes = new Graphics2DDebugDraw(g, transform, layers);
        clear(Palette.BACKGROUND);
    }

    /** Renders {@code snapshot} into a new image with every layer shown. */
    public static BufferedImage render(WorldSnapshot snapshot, ScreenTransform transform) {
        ImageDebugDraw draw = new ImageDebugDraw(transform);
        SnapshotPainter.paint(snapshot, draw);
        return draw.image();
    }

    public void clear(int rgb) {
        g.setColor(new Color(rgb));
        g.fillRect(0, 0, image.getWidth(), image.getHeight());
    }

    public BufferedImage image() {
        return image;
    }

    /** Writes the image as PNG: to a temporary file beside {@code target}, then renamed over it. */
    public void writePng(Path target) throws IOException {
        Path dir = target.toAbsolutePath().getParent();
        Path tmp = Files.createTempFile(dir, ".debugdraw-", ".png.tmp");
        try {
            if (!ImageIO.write(image, "png", tmp.toFile())) {
                throw new IOException("no PNG writer available for " + target);
            }
            Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    @Override
    public ScreenTransform screenTransform() {
        return strokes.screenTransform();
    }

    @Override
    public boolean shows(Layer layer) {
        return strokes.shows(layer);
    }

    @Override
    public void drawLine(double x1, double y1, double x2, double y2, int rgb) {
        strokes.drawLine(x1, y1, x2, y2, rgb);
    }

    @Override
    public void drawCircle(double cx, double cy, double radius, int rgb) {
        strokes.drawCircle(cx, cy, radius, rgb);
    }

    @Override
    public void drawPolygon(double[] xs, double[] ys, int count, int rgb) {
        strokes.drawPolygon(xs, ys, count, rgb);
    }
}
