package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import javax.imageio.ImageIO;

/**
 * Screenshots of the window compared against the stored ones in
 * {@code src/test/resources/spacetow/desktop/screens/}. A pixel differs when one of its channels
 * is more than {@value #CHANNEL_TOLERANCE} levels off; at most {@value #DIFFERING_PERCENT} % of the
 * pixels may differ, which absorbs anti-aliasing and font rasterisation of another JDK or font
 * version but not a moved, missing or recoloured element (the ship alone covers about 1 %). A
 * failing comparison leaves {@code NAME-diff.png} beside the screenshot, differing pixels in red.
 * {@code -Ddesktop.screens.update=true} stores the new screenshots instead.
 */
final class Screenshots {
    static final int CHANNEL_TOLERANCE = 48;
    static final double DIFFERING_PERCENT = 0.5;
    private static final Path STORED = Path.of("src/test/resources/spacetow/desktop/screens");

    private Screenshots() {
    }

    static void assertMatchesStored(Path shot, String name) throws IOException {
        if (Boolean.getBoolean("desktop.screens.update")) {
            Files.createDirectories(STORED);
            Files.copy(shot, STORED.resolve(name + ".png"), StandardCopyOption.REPLACE_EXISTING);
            return;
        }
        BufferedImage actual = ImageIO.read(shot.toFile());
        BufferedImage expected;
        try (InputStream in = Screenshots.class.getResourceAsStream("screens/" + name + ".png")) {
            assertNotNull(in, "no stored screenshot screens/" + name + ".png");
            expected = ImageIO.read(in);
        }
        assertEquals(expected.getWidth() + "x" + expected.getHeight(), actual.getWidth() + "x" + actual.getHeight(),
                name + ": screenshot size");
        BufferedImage diff = new BufferedImage(actual.getWidth(), actual.getHeight(), BufferedImage.TYPE_INT_RGB);
        long differing = 0;
        for (int y = 0; y < actual.getHeight(); y++) {
            for (int x = 0; x < actual.getWidth(); x++) {
                int a = actual.getRGB(x, y);
                boolean differs = channelDistance(a, expected.getRGB(x, y)) > CHANNEL_TOLERANCE;
                diff.setRGB(x, y, differs ? 0xff0000 : (a >> 2) & 0x3f3f3f);
                differing += differs ? 1 : 0;
            }
        }
        double percent = 100.0 * differing / ((double) actual.getWidth() * actual.getHeight());
        if (percent > DIFFERING_PERCENT) {
            ImageIO.write(diff, "png", shot.resolveSibling(name + "-diff.png").toFile());
        }
        assertTrue(percent <= DIFFERING_PERCENT, String.format(java.util.Locale.ROOT,
                "%s: %.2f %% of the pixels differ from the stored screenshot (at most %.1f %%); see %s-diff.png",
                name, percent, DIFFERING_PERCENT, name));
    }

    private static int channelDistance(int p, int q) {
        int d = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            d = Math.max(d, Math.abs(((p >> shift) & 0xff) - ((q >> shift) & 0xff)));
        }
        return d;
    }
}
