package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.awt.event.KeyEvent;
import org.junit.jupiter.api.Test;
import spacetow.input.Control;
import spacetow.input.InputFrame;

class KeySamplerTest {
    @Test
    void aHeldKeyIsInEveryUpdateUntilReleased() {
        KeySampler keys = new KeySampler();
        keys.press(Control.THRUST);
        assertEquals(InputFrame.NONE.with(Control.THRUST), keys.sample());
        assertEquals(InputFrame.NONE.with(Control.THRUST), keys.sample());
        keys.release(Control.THRUST);
        assertEquals(InputFrame.NONE, keys.sample());
    }

    @Test
    void aTapBetweenTwoUpdatesCountsForTheNextUpdateOnly() {
        KeySampler keys = new KeySampler();
        keys.press(Control.TOW);
        keys.release(Control.TOW);
        assertEquals(InputFrame.NONE.with(Control.TOW), keys.sample());
        assertEquals(InputFrame.NONE, keys.sample());
    }

    @Test
    void anAutoRepeatedPressDoesNotHoldAKeyPastItsRelease() {
        KeySampler keys = new KeySampler();
        keys.press(Control.RIGHT);
        assertEquals(InputFrame.NONE.with(Control.RIGHT), keys.sample());
        keys.press(Control.RIGHT); // auto-repeat while held, after the sample
        keys.release(Control.RIGHT);
        assertEquals(InputFrame.NONE, keys.sample(), "released before this update: not in it");
    }

    @Test
    void clearForgetsHeldAndTappedKeys() {
        KeySampler keys = new KeySampler();
        keys.press(Control.LEFT);
        keys.press(Control.RIGHT);
        keys.release(Control.RIGHT);
        keys.clear();
        assertEquals(InputFrame.NONE, keys.sample());
    }

    @Test
    void keysMapToControlsAndWindowKeysNeverReachTheGame() {
        assertEquals(Control.LEFT, KeySampler.control(KeyEvent.VK_LEFT));
        assertEquals(Control.LEFT, KeySampler.control(KeyEvent.VK_A));
        assertEquals(Control.RIGHT, KeySampler.control(KeyEvent.VK_RIGHT));
        assertEquals(Control.RIGHT, KeySampler.control(KeyEvent.VK_D));
        assertEquals(Control.THRUST, KeySampler.control(KeyEvent.VK_UP));
        assertEquals(Control.THRUST, KeySampler.control(KeyEvent.VK_W));
        assertEquals(Control.TOW, KeySampler.control(KeyEvent.VK_SPACE));
        assertEquals(Control.OTHER, KeySampler.control(KeyEvent.VK_ENTER));
        assertEquals(Control.OTHER, KeySampler.control(KeyEvent.VK_X));
        assertNull(KeySampler.control(KeyEvent.VK_ESCAPE));
        assertNull(KeySampler.control(KeyEvent.VK_F3));
        assertNull(KeySampler.control(KeyEvent.VK_F5));
        assertNull(KeySampler.control(KeyEvent.VK_M));
        assertNull(KeySampler.control(KeyEvent.VK_SHIFT));
    }
}
