package spacetow.desktop;

import crappy.math.DMath;

/**
 * The game's sounds, synthesized as 16-bit mono samples at {@link #RATE} Hz: no audio files.
 * One-shot clips (tow, crash, win) are made once; thrust is a continuous rumble the mixer draws
 * from {@link #thrustNoise} sample by sample.
 */
final class SoundClips {
    static final float RATE = 22050.0f;

    private SoundClips() {
    }

    /** The rope snapping taut: a quick rising chirp from 300 to 900 Hz with a plucked decay. */
    static short[] tow() {
        int n = (int) (RATE * 0.18);
        short[] out = new short[n];
        double phase = 0.0;
        for (int i = 0; i < n; i++) {
            double t = i / (double) n;
            double frequency = 300.0 + 600.0 * t;
            phase += DMath.TWO_PI * frequency / RATE;
            double square = DMath.sin(phase) >= 0.0 ? 1.0 : -1.0;
            out[i] = sample(0.35 * square * (1.0 - t) * (1.0 - t));
        }
        return out;
    }

    /** An explosion: low-passed noise with an exponential decay over a low 55 Hz thump. */
    static short[] crash() {
        int n = (int) (RATE * 0.9);
        short[] out = new short[n];
        Noise noise = new Noise(0x5EED_C2A5L);
        double smooth = 0.0;
        for (int i = 0; i < n; i++) {
            double seconds = i / RATE;
            smooth += 0.25 * (noise.next() - smooth);
            double thump = DMath.sin(DMath.TWO_PI * 55.0 * seconds) * DMath.exp(-seconds * 8.0);
            out[i] = sample((0.7 * smooth + 0.5 * thump) * DMath.exp(-seconds * 4.5));
        }
        return out;
    }

    /** A fanfare: C5, E5, G5, C6, each 0.13 s, sine with a soft attack and decay. */
    static short[] win() {
        double[] notes = {523.25, 659.25, 783.99, 1046.5};
        int each = (int) (RATE * 0.13);
        short[] out = new short[each * notes.length + (int) (RATE * 0.25)];
        for (int k = 0; k < notes.length; k++) {
            int length = k == notes.length - 1 ? out.length - k * each : each;
            for (int i = 0; i < length; i++) {
                double seconds = i / RATE;
                double envelope = Math.min(1.0, seconds * 200.0) * DMath.exp(-seconds * (k == notes.length - 1 ? 4.0 : 9.0));
                double tone = DMath.sin(DMath.TWO_PI * notes[k] * seconds) + 0.3 * DMath.sin(DMath.TWO_PI * 2 * notes[k] * seconds);
                out[k * each + i] = sample(0.3 * tone * envelope);
            }
        }
        return out;
    }

    /** A source of thrust rumble: noise through two one-pole low-pass filters (a deep hiss). */
    static Noise thrustNoise() {
        return new Noise(0x7485_7545L);
    }

    static short sample(double value) {
        double clamped = Math.max(-1.0, Math.min(1.0, value));
        return (short) Math.round(clamped * Short.MAX_VALUE);
    }

    /** Seeded white noise in [-1, 1) (SplitMix64), with a filtered output for the rumble. */
    static final class Noise {
        private long state;
        private double low1;
        private double low2;

        Noise(long seed) {
            this.state = seed;
        }

        double next() {
            state += 0x9E3779B97F4A7C15L;
            long z = state;
            z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
            z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
            z = z ^ (z >>> 31);
            return (z >>> 11) * 0x1.0p-52 - 1.0;
        }

        /** The next rumble sample, about −0.3 .. 0.3. */
        double rumble() {
            low1 += 0.08 * (next() - low1);
            low2 += 0.08 * (low1 - low2);
            return 2.5 * low2;
        }
    }
}
