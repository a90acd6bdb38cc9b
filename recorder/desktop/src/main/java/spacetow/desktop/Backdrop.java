package spacetow.desktop;

import crappy.draw.ScreenTransform;
import crappy.geometry.Aabb;
import java.awt.Color;
import java.awt.GradientPaint;
import java.awt.Graphics2D;
import spacetow.level.BackgroundDef;

/**
 * A level's sky, generated from its {@link BackgroundDef}: a vertical gradient from the top colour
 * at the top of the level to the bottom colour at its floor, and a star field fixed to the world
 * (so it scrolls with the cave), placed by a SplitMix64 generator seeded with the level's star
 * seed. No image files: the same description always gives the same picture.
 */
final class Backdrop {
    /** Stars are scattered over the level bounds grown by this many metres, so the edges are not bare. */
    private static final double MARGIN = 12.0;

    private final BackgroundDef def;
    private final Color top;
    private final Color bottom;
    private final double[] starX;
    private final double[] starY;
    private final float[] starBrightness;
    private final Aabb bounds;

    Backdrop(BackgroundDef def, Aabb levelBounds) {
        this.def = def;
        this.bounds = levelBounds;
        this.top = colour(def.top());
        this.bottom = colour(def.bottom());
        int n = Math.max(0, def.stars());
        starX = new double[n];
        starY = new double[n];
        starBrightness = new float[n];
        long state = def.starSeed();
        for (int i = 0; i < n; i++) {
            state += 0x9E3779B97F4A7C15L;
            starX[i] = levelBounds.minX() - MARGIN + unit(state) * (levelBounds.width() + 2 * MARGIN);
            state += 0x9E3779B97F4A7C15L;
            starY[i] = levelBounds.minY() - MARGIN + unit(state) * (levelBounds.height() + 2 * MARGIN);
            state += 0x9E3779B97F4A7C15L;
            starBrightness[i] = (float) (0.35 + 0.65 * unit(state));
        }
    }

    /** True when this backdrop was made for {@code other} and these bounds (so it can be reused). */
    boolean isFor(BackgroundDef other, Aabb levelBounds) {
        return def.equals(other) && bounds.equals(levelBounds);
    }

    /** Fills the whole view: gradient, then stars. */
    void paint(Graphics2D g, ScreenTransform t) {
        float yTop = (float) t.screenY(bounds.maxY());
        float yBottom = (float) t.screenY(bounds.minY());
        if (yBottom - yTop < 1.0f) {
            yBottom = yTop + 1.0f;
        }
        g.setPaint(new GradientPaint(0.0f, yTop, top, 0.0f, yBottom, bottom));
        g.fillRect(0, 0, t.width(), t.height());
        int size = Math.max(1, (int) Math.round(t.height() / 360.0));
        for (int i = 0; i < starX.length; i++) {
            int x = (int) Math.round(t.screenX(starX[i]));
            int y = (int) Math.round(t.screenY(starY[i]));
            if (x >= 0 && y >= 0 && x < t.width() && y < t.height()) {
                float b = starBrightness[i];
                g.setColor(new Color(b, b, Math.min(1.0f, b + 0.1f)));
                g.fillRect(x, y, size, size);
            }
        }
    }

    /** A SplitMix64 output of {@code state} mapped to [0, 1). */
    private static double unit(long state) {
        long z = state;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        z = z ^ (z >>> 31);
        return (z >>> 11) * 0x1.0p-53;
    }

    /** "#rrggbb" as a colour; anything else (the level reader checks the format) as black. */
    static Color colour(String hex) {
        if (hex != null && hex.length() == 7 && hex.charAt(0) == '#') {
            try {
                return new Color(Integer.parseInt(hex.substring(1), 16));
            } catch (NumberFormatException e) {
                return Color.BLACK;
            }
        }
        return Color.BLACK;
    }
}
