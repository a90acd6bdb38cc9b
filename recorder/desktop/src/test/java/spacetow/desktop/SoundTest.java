package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.Vec2;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.game.GameEvent;
import spacetow.game.Layer;
import spacetow.game.Role;

class SoundTest {
    @Test
    void clipsAreShortAudibleAndNeverClipped() {
        for (short[] clip : List.of(SoundClips.tow(), SoundClips.crash(), SoundClips.win())) {
            assertTrue(clip.length > SoundClips.RATE * 0.1 && clip.length < SoundClips.RATE * 1.5, "length " + clip.length);
            int peak = 0;
            for (short s : clip) {
                peak = Math.max(peak, Math.abs(s));
            }
            assertTrue(peak > 3000, "audible, peak " + peak);
            assertTrue(peak < Short.MAX_VALUE, "not clipped, peak " + peak);
        }
    }

    @Test
    void openingSoundNeverFailsWhetherOrNotThereIsADevice() {
        assertDoesNotThrow(() -> {
            try (Sound sound = Sound.open(false)) {
                sound.setThrusting(true);
                sound.onEvents(List.of(new GameEvent.Crash(1, Role.SHIP, Vec2.ZERO, Layer.WALLS)));
                sound.setMuted(true);
                assertTrue(sound.isMuted());
            }
        });
    }

    @Test
    void silentSoundHasNoDevice() {
        try (Sound sound = Sound.silent()) {
            assertFalse(sound.hasDevice());
            sound.onEvents(List.of(new GameEvent.Win(3, Vec2.ZERO)));
        }
    }
}
