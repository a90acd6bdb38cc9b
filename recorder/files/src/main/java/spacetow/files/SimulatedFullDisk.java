package spacetow.files;

import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.FileSystemException;
import java.nio.file.Path;

/**
 * A disk that fills up after a given number of bytes, for the tests of what every writing command
 * does on a full disk where a small file system cannot be mounted. Off unless {@link #after} is
 * called (the CLI does so only when its tests ask through a system property); when on, every
 * temporary file {@link OutputFile#open} creates fails with the operating system's "No space left
 * on device" once that many bytes have reached it.
 */
public final class SimulatedFullDisk {
    /** The reason the operating system gives for a full disk (ENOSPC). */
    static final String NO_SPACE = "No space left on device";

    private static volatile long capacity = -1;

    private SimulatedFullDisk() {
    }

    /** From now on, every output's temporary file holds at most {@code bytes} bytes. */
    public static void after(long bytes) {
        if (bytes < 0) {
            throw new IllegalArgumentException("a capacity of " + bytes + " bytes");
        }
        capacity = bytes;
    }

    /** {@code out} as it is, or limited to the simulated capacity when one is set. */
    static OutputStream limit(Path partial, OutputStream out) {
        long bytes = capacity;
        return bytes < 0 ? out : new Limited(partial, out, bytes);
    }

    /** Passes bytes on until the capacity is reached, then fails as a full disk does. */
    private static final class Limited extends FilterOutputStream {
        private final Path file;
        private long room;

        Limited(Path file, OutputStream out, long room) {
            super(out);
            this.file = file;
            this.room = room;
        }

        @Override
        public void write(int b) throws IOException {
            write(new byte[] {(byte) b}, 0, 1);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            int fits = (int) Math.min(len, room);
            out.write(b, off, fits);
            room -= fits;
            if (fits < len) {
                throw new FileSystemException(file.toString(), null, NO_SPACE);
            }
        }
    }
}
