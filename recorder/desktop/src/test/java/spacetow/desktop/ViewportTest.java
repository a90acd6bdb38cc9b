package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.Vec2;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import spacetow.game.Camera;

class ViewportTest {
    @ParameterizedTest
    @CsvSource({"960, 540", "640, 400", "900, 900", "1920, 1080", "300, 1000", "2000, 300", "1, 1"})
    void viewKeepsSixteenByNineCentredInsideAnyWindow(int width, int height) {
        Viewport v = Viewport.fit(width, height);
        assertTrue(v.width() <= Math.max(1, width) && v.height() <= Math.max(1, height), "fits inside");
        assertTrue(v.width() == Math.max(1, width) || v.height() == Math.max(1, height), "fills one direction");
        // Integer pixels: the aspect is 16:9 to within one pixel of rounding.
        assertTrue(Math.abs(v.width() * 9L - v.height() * 16L) <= 16, v.toString());
        assertTrue(Math.abs(v.x() * 2 + v.width() - Math.max(1, width)) <= 1, "centred horizontally");
        assertTrue(Math.abs(v.y() * 2 + v.height() - Math.max(1, height)) <= 1, "centred vertically");
    }

    @ParameterizedTest
    @CsvSource({"960, 540", "640, 400", "1280, 720"})
    void theViewAlwaysShowsTheSameHeightOfWorld(int width, int height) {
        Viewport v = Viewport.fit(width, height);
        double shown = v.height() / v.transform(new Vec2(3.0, -2.0)).pixelsPerMetre();
        assertEquals(Camera.VIEW_HEIGHT, shown, 1e-12);
    }
}
