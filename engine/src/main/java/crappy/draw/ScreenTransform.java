package crappy.draw;

import crappy.geometry.Aabb;

/**
 * World-to-screen mapping: world point {@code (centerX, centerY)}
 * lands in the middle of a {@code width × height} pixel screen, one metre is {@code pixelsPerMetre}
 * pixels, and y points up in the world but down on the screen. Every value is checked finite on
 * construction, so a camera can never jump to NaN or infinity.
 */
public record ScreenTransform(double pixelsPerMetre, double centerX, double centerY, int width, int height) {
    public ScreenTransform {
        if (!(pixelsPerMetre > 0.0) || !Double.isFinite(pixelsPerMetre)) {
            throw new IllegalArgumentException("screen pixelsPerMetre must be > 0 and finite but was " + pixelsPerMetre);
        }
        if (!Double.isFinite(centerX) || !Double.isFinite(centerY)) {
            throw new IllegalArgumentException("screen center must be finite but was (" + centerX + ", " + centerY + ")");
        }
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("screen size must be at least 1 × 1 pixels but was " + width + " × "
                    + height);
        }
    }

    /** The largest scale that shows all of {@code world} with {@code marginPixels} to spare on each side. */
    public static ScreenTransform fit(Aabb world, int width, int height, int marginPixels) {
        double usableW = Math.max(1, width - 2 * marginPixels);
        double usableH = Math.max(1, height - 2 * marginPixels);
        double spanX = Math.max(world.width(), 1e-9);
        double spanY = Math.max(world.height(), 1e-9);
        double scale = Math.min(usableW / spanX, usableH / spanY);
        return new ScreenTransform(scale, 0.5 * (world.minX() + world.maxX()), 0.5 * (world.minY() + world.maxY()),
                width, height);
    }

    public double screenX(double worldX) {
        return 0.5 * width + (worldX - centerX) * pixelsPerMetre;
    }

    public double screenY(double worldY) {
        return 0.5 * height - (worldY - centerY) * pixelsPerMetre;
    }

    public double screenLength(double worldLength) {
        return worldLength * pixelsPerMetre;
    }

    public double worldX(double screenX) {
        return centerX + (screenX - 0.5 * width) / pixelsPerMetre;
    }

    public double worldY(double screenY) {
        return centerY - (screenY - 0.5 * height) / pixelsPerMetre;
    }
}
