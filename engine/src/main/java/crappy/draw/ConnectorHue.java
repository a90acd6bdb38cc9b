package crappy.draw;

/**
 * Connector colouring: yellow at natural length, redder as it is compressed (pure red at
 * half its natural length or less), greener as it is stretched (pure green at 1.5× or more). The
 * hue runs linearly from 0° (red) through 60° (yellow) to 120° (green) at full saturation and
 * brightness: hue = 60° + 120°·(stretch - 1), clamped.
 */
public final class ConnectorHue {
    /** Colour for a stretch that is not a number (a zero natural length at zero length). */
    public static final int UNDEFINED = 0x808080;

    private ConnectorHue() {
    }

    /** 0xRRGGBB for {@code stretch} = length / natural length. */
    public static int rgb(double stretch) {
        if (Double.isNaN(stretch)) {
            return UNDEFINED;
        }
        double hue = Math.max(0.0, Math.min(120.0, 60.0 + 120.0 * (stretch - 1.0)));
        int red;
        int green;
        if (hue <= 60.0) {
            red = 255;
            green = (int) Math.round(255.0 * hue / 60.0);
        } else {
            red = (int) Math.round(255.0 * (120.0 - hue) / 60.0);
            green = 255;
        }
        return red << 16 | green << 8;
    }
}
