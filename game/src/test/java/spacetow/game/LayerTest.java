package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The layer table as docs/game-rules.md states it, pair by pair. */
class LayerTest {
    @Test
    void shipTouchesOnlyWallsAndPayload() {
        assertTrue(Layer.SHIP.touches(Layer.WALLS));
        assertTrue(Layer.SHIP.touches(Layer.PAYLOAD));
        assertFalse(Layer.SHIP.touches(Layer.SHIP));
        assertFalse(Layer.SHIP.touches(Layer.FINISH_LINE));
        assertFalse(Layer.SHIP.touches(Layer.DEBRIS));
    }

    @Test
    void payloadTouchesOnlyShipWallsAndFinishLine() {
        assertTrue(Layer.PAYLOAD.touches(Layer.SHIP));
        assertTrue(Layer.PAYLOAD.touches(Layer.WALLS));
        assertTrue(Layer.PAYLOAD.touches(Layer.FINISH_LINE));
        assertFalse(Layer.PAYLOAD.touches(Layer.PAYLOAD));
        assertFalse(Layer.PAYLOAD.touches(Layer.DEBRIS));
    }

    @Test
    void debrisTouchesOnlyDebrisAndWalls() {
        assertTrue(Layer.DEBRIS.touches(Layer.DEBRIS));
        assertTrue(Layer.DEBRIS.touches(Layer.WALLS));
        assertFalse(Layer.DEBRIS.touches(Layer.SHIP));
        assertFalse(Layer.DEBRIS.touches(Layer.PAYLOAD));
        assertFalse(Layer.DEBRIS.touches(Layer.FINISH_LINE));
    }

    @Test
    void finishLineTouchesOnlyThePayload() {
        for (Layer other : Layer.values()) {
            assertEquals(other == Layer.PAYLOAD, Layer.FINISH_LINE.touches(other), other.name());
        }
    }

    @Test
    void wallsTouchEverythingButThemselvesAndTheFinishLine() {
        for (Layer other : Layer.values()) {
            boolean expected = other != Layer.WALLS && other != Layer.FINISH_LINE;
            assertEquals(expected, Layer.WALLS.touches(other), other.name());
        }
    }

    @Test
    void tableIsSymmetric() {
        for (Layer a : Layer.values()) {
            for (Layer b : Layer.values()) {
                assertEquals(a.touches(b), b.touches(a), a + " / " + b);
            }
        }
    }

    @Test
    void tagsAreDistinctSingleBits() {
        int all = 0;
        for (Layer layer : Layer.values()) {
            assertEquals(1, Integer.bitCount(layer.tag()));
            assertEquals(0, all & layer.tag());
            all |= layer.tag();
            assertEquals(layer, Layer.ofTags(layer.tag()));
        }
        assertNull(Layer.ofTags(0));
    }
}
