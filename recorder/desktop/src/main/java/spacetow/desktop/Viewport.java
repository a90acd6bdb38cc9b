package spacetow.desktop;

import crappy.draw.ScreenTransform;
import crappy.math.Vec2;
import spacetow.game.Camera;

/**
 * Where the game view sits inside a component of any size: the largest 16:9 rectangle that fits,
 * centred, with bars on the other sides. The view always shows {@link Camera#VIEW_HEIGHT} metres of
 * world vertically, so resizing the window rescales the picture instead of showing more or less of
 * the cave: the game is playable at any window size.
 *
 * @param x left of the view in component pixels
 * @param y top of the view in component pixels
 */
record Viewport(int x, int y, int width, int height) {
    static final int ASPECT_WIDTH = 16;
    static final int ASPECT_HEIGHT = 9;

    /** The fixed-aspect view inside a {@code componentWidth × componentHeight} area (at least 1 × 1). */
    static Viewport fit(int componentWidth, int componentHeight) {
        int w = Math.max(1, componentWidth);
        int h = Math.max(1, componentHeight);
        int viewW;
        int viewH;
        if ((long) w * ASPECT_HEIGHT >= (long) h * ASPECT_WIDTH) {
            // Wider than 16:9: full height, bars left and right.
            viewH = h;
            viewW = Math.max(1, Math.min(w, (int) Math.round(h * (double) ASPECT_WIDTH / ASPECT_HEIGHT)));
        } else {
            viewW = w;
            viewH = Math.max(1, Math.min(h, (int) Math.round(w * (double) ASPECT_HEIGHT / ASPECT_WIDTH)));
        }
        return new Viewport((w - viewW) / 2, (h - viewH) / 2, viewW, viewH);
    }

    /** World-to-view transform (view-local pixels) looking at {@code center}. */
    ScreenTransform transform(Vec2 center) {
        return new ScreenTransform(height / Camera.VIEW_HEIGHT, center.x(), center.y(), width, height);
    }
}
