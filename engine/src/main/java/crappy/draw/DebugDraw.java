package crappy.draw;

/**
 * The debug-drawing interface (after Box2D's b2DebugDraw): an
 * implementation supplies a few primitives in screen pixels and a {@link ScreenTransform};
 * {@link SnapshotPainter} turns a world snapshot into calls to them. Colours are 0xRRGGBB.
 * Every layer is shown unless {@link #shows(Layer)} is overridden to hide it.
 */
public interface DebugDraw {
    /** How world coordinates map to this drawing's pixels. */
    ScreenTransform screenTransform();

    void drawLine(double x1, double y1, double x2, double y2, int rgb);

    /** Outline of a circle of {@code radius} pixels about (cx, cy). */
    void drawCircle(double cx, double cy, double radius, int rgb);

    /** Closed outline through the first {@code count} points. */
    void drawPolygon(double[] xs, double[] ys, int count, int rgb);

    /** Whether {@code layer} is drawn; all are by default. */
    default boolean shows(Layer layer) {
        return true;
    }

    /** Seconds of motion a velocity line shows: its length is |v| times this. */
    default double velocityLineSeconds() {
        return 0.25;
    }

    /** World length of orientation lines, in metres. */
    default double orientationLineLength() {
        return 0.5;
    }
}
