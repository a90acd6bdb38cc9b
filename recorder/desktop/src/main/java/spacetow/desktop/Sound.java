package spacetow.desktop;

import java.util.ArrayList;
import java.util.List;
import javax.sound.sampled.AudioFormat;
import javax.sound.sampled.AudioSystem;
import javax.sound.sampled.LineUnavailableException;
import javax.sound.sampled.SourceDataLine;
import spacetow.game.GameEvent;

/**
 * Plays the synthesized sounds on a mixer thread of its own: the thrust rumble while the engine
 * fires, and the tow, crash and win clips when their events happen. Without an audio device (or
 * when opening one fails for any reason) it stays silent; sound is never an error. Muting keeps
 * the mixer running and writes silence.
 */
final class Sound implements AutoCloseable {
    /** Samples per mixer block: about 23 ms, short enough that sounds follow the game closely. */
    private static final int BLOCK = 512;

    private final short[] towClip = SoundClips.tow();
    private final short[] crashClip = SoundClips.crash();
    private final short[] winClip = SoundClips.win();
    private final List<Voice> voices = new ArrayList<>();
    private final SoundClips.Noise rumble = SoundClips.thrustNoise();
    private volatile boolean thrusting;
    private volatile boolean muted;
    private volatile boolean running = true;
    private final SourceDataLine line;
    private final Thread mixer;
    private double thrustLevel;

    private Sound(SourceDataLine line) {
        this.line = line;
        if (line != null) {
            mixer = new Thread(this::mix, "spacetow-sound");
            mixer.setDaemon(true);
            mixer.start();
        } else {
            mixer = null;
        }
    }

    /** Sound on the default audio device, or silent sound when there is none. */
    static Sound open(boolean muted) {
        Sound sound = new Sound(openLine());
        sound.muted = muted;
        return sound;
    }

    /** Sound that never touches an audio device (tests, headless). */
    static Sound silent() {
        return new Sound(null);
    }

    private static SourceDataLine openLine() {
        try {
            AudioFormat format = new AudioFormat(SoundClips.RATE, 16, 1, true, false);
            SourceDataLine line = AudioSystem.getSourceDataLine(format);
            line.open(format, BLOCK * 2 * 4);
            line.start();
            return line;
        } catch (LineUnavailableException | IllegalArgumentException | IllegalStateException | SecurityException
                | UnsupportedOperationException e) {
            // No device, no mixer, or no permission: play silently, as promised.
            return null;
        }
    }

    /** True when an audio device is open. */
    boolean hasDevice() {
        return line != null;
    }

    boolean isMuted() {
        return muted;
    }

    void setMuted(boolean on) {
        muted = on;
    }

    /** The engine rumbles while {@code on}. */
    void setThrusting(boolean on) {
        thrusting = on;
    }

    /** Starts the clips for this update's events. */
    void onEvents(List<GameEvent> events) {
        for (GameEvent event : events) {
            if (event instanceof GameEvent.TowAttached) {
                play(towClip);
            } else if (event instanceof GameEvent.Crash) {
                play(crashClip);
            } else if (event instanceof GameEvent.Win) {
                play(winClip);
            }
        }
    }

    private void play(short[] clip) {
        if (line == null) {
            return;
        }
        synchronized (voices) {
            voices.add(new Voice(clip));
        }
    }

    /** The mixer loop: fills one block at a time; the line's blocking write paces it. */
    private void mix() {
        short[] block = new short[BLOCK];
        byte[] bytes = new byte[BLOCK * 2];
        try {
            while (running) {
                fill(block);
                for (int i = 0; i < BLOCK; i++) {
                    short s = muted ? 0 : block[i];
                    bytes[2 * i] = (byte) s;
                    bytes[2 * i + 1] = (byte) (s >> 8);
                }
                line.write(bytes, 0, bytes.length);
            }
        } catch (IllegalStateException | IllegalArgumentException e) {
            // The line was closed under the write, or the device went away: sound simply stops.
        }
    }

    private void fill(short[] block) {
        double target = thrusting ? 1.0 : 0.0;
        synchronized (voices) {
            for (int i = 0; i < block.length; i++) {
                // Fade the rumble in and out over ~10 ms so it does not click.
                thrustLevel += (target - thrustLevel) * 0.005;
                double sum = 0.35 * thrustLevel * rumble.rumble();
                for (Voice v : voices) {
                    sum += v.next() / (double) Short.MAX_VALUE;
                }
                block[i] = SoundClips.sample(sum);
            }
            voices.removeIf(Voice::done);
        }
    }

    @Override
    public void close() {
        running = false;
        if (line != null) {
            line.stop();
            line.flush();
            line.close();
        }
    }

    /** One playing clip and how far it has got. */
    private static final class Voice {
        private final short[] clip;
        private int at;

        Voice(short[] clip) {
            this.clip = clip;
        }

        int next() {
            return at < clip.length ? clip[at++] : 0;
        }

        boolean done() {
            return at >= clip.length;
        }
    }
}
