package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.draw.ScreenTransform;
import crappy.geometry.Aabb;
import java.awt.Graphics2D;
import java.awt.Image;
import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.level.BackgroundDef;

/** The pictures made in code: backdrops are a pure function of their description, the icon exists at every size. */
class ArtworkTest {
    private static int[] pixels(BackgroundDef def) {
        Aabb bounds = new Aabb(-5, -10, 5, 5);
        BufferedImage image = new BufferedImage(320, 180, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new Backdrop(def, bounds).paint(g, ScreenTransform.fit(bounds, 320, 180, 4));
        g.dispose();
        return image.getRGB(0, 0, 320, 180, null, 0, 320);
    }

    @Test
    void theSameBackgroundDescriptionDrawsTheSamePixels() {
        BackgroundDef def = new BackgroundDef("#04050d", "#1b2238", 120, 11);
        assertArrayEquals(pixels(def), pixels(def));
    }

    @Test
    void anotherStarSeedOrColourDrawsAnotherSky() {
        BackgroundDef def = new BackgroundDef("#04050d", "#1b2238", 120, 11);
        assertFalse(java.util.Arrays.equals(pixels(def), pixels(new BackgroundDef("#04050d", "#1b2238", 120, 12))));
        assertFalse(java.util.Arrays.equals(pixels(def), pixels(new BackgroundDef("#300000", "#1b2238", 120, 11))));
    }

    @Test
    void gradientRunsFromTheTopColourToTheBottomColour() {
        int[] p = pixels(new BackgroundDef("#ff0000", "#0000ff", 0, 1));
        // fit() with a 4 px margin puts the level's top near row 4 and its floor near row 175.
        int top = p[2 * 320 + 160];
        int bottom = p[177 * 320 + 160];
        assertTrue(((top >> 16) & 0xff) > 0xf0 && (top & 0xff) < 0x10, Integer.toHexString(top));
        assertTrue((bottom & 0xff) > 0xf0 && ((bottom >> 16) & 0xff) < 0x10, Integer.toHexString(bottom));
    }

    @Test
    void theIconIsDrawnAtEverySizeAWindowManagerMayAskFor() {
        List<Image> icons = GameIcon.images();
        assertEquals(6, icons.size());
        for (Image icon : icons) {
            BufferedImage b = (BufferedImage) icon;
            assertEquals(b.getWidth(), b.getHeight());
            int centre = b.getRGB(b.getWidth() / 2, b.getHeight() / 2);
            assertEquals(0xff, (centre >>> 24), "the icon is opaque in the middle");
        }
    }
}
