package spacetow.cli.desktop;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import spacetow.cli.ReadLimitsMixin;
import spacetow.cli.UserInputException;
import spacetow.input.FormatException;
import spacetow.mcap.McapFormatException;
import spacetow.mcap.ReadOptions;
import spacetow.desktop.TraceWindows;
import spacetow.trace.RunInfo;
import spacetow.trace.TraceFormatException;

/** Reading game traces and checking output paths and the display, with one-line errors for the desktop commands. */
final class DesktopFiles {
    private DesktopFiles() {
    }

    /**
     * The game trace in {@code file} opened for the viewer or a picture, read a window at a time
     * through its indexes; a missing, damaged or scene trace is a {@link UserInputException}. The
     * caller closes it.
     */
    static TraceWindows openGameTrace(Path file, ReadOptions limits) {
        TraceWindows trace = read(file, () -> TraceWindows.open(file, limits));
        try {
            requireGame(file, trace.run());
        } catch (UserInputException e) {
            closeQuietly(trace);
            throw e;
        }
        return trace;
    }

    /** Something read from a trace file, which may fail as reading it does. */
    interface Reading<T> {
        T read() throws IOException;
    }

    private static <T> T read(Path file, Reading<T> reading) {
        if (!Files.exists(file)) {
            throw new UserInputException(file + ": no such file");
        }
        if (!Files.isRegularFile(file)) {
            throw new UserInputException(file + ": not a regular file");
        }
        return reading(file, reading);
    }

    /**
     * What {@code reading} gives, reading more of the trace in {@code file} (a window of an open
     * trace, say); a damaged file or trace met on the way is a {@link UserInputException}.
     */
    static <T> T reading(Path file, Reading<T> reading) {
        try {
            return reading.read();
        } catch (UncheckedIOException e) {
            throw refused(file, e.getCause());
        } catch (IOException e) {
            throw refused(file, e);
        } catch (TraceFormatException e) {
            throw new UserInputException(file + ": not a valid trace: " + e.getMessage(), e);
        } catch (FormatException e) {
            throw new UserInputException(file + ": the embedded level does not parse: " + e.getMessage(), e);
        }
    }

    private static UserInputException refused(Path file, IOException e) {
        if (e instanceof McapFormatException mcap) {
            return new UserInputException(file + ": not a readable MCAP file: " + e.getMessage()
                    + ReadLimitsMixin.hint(mcap), e);
        }
        if (e instanceof NoSuchFileException) {
            return new UserInputException(file + ": no such file", e);
        }
        if (e instanceof AccessDeniedException) {
            return new UserInputException(file + ": permission denied", e);
        }
        return new UserInputException(file + ": " + e, e);
    }

    private static void requireGame(Path file, RunInfo run) {
        if (!run.kind().equals("game")) {
            throw new UserInputException(file + ": run kind is '" + run.kind()
                    + "', expected a game trace (a SpaceTow level played from inputs)");
        }
    }

    private static void closeQuietly(TraceWindows trace) {
        try {
            trace.close();
        } catch (IOException e) {
            // refused already: the refusal is what the user needs to see
        }
    }

    /**
     * Rejects running a window without a usable display, naming why: none at all (headless), or
     * one that cannot be reached (DISPLAY names a server that is gone), found by asking for its
     * screens before any window is made. The cause is kept for --verbose.
     */
    static void requireDisplay(String command) {
        String display = System.getenv("DISPLAY");
        String named = display == null ? "unset" : "'" + display + "'";
        if (GraphicsEnvironment.isHeadless()) {
            String why = Boolean.getBoolean("java.awt.headless") ? "java.awt.headless is true"
                    : "no display is available (DISPLAY is " + named + ")";
            throw noDisplay(command, why, null);
        }
        try {
            if (GraphicsEnvironment.getLocalGraphicsEnvironment().getScreenDevices().length == 0) {
                throw noDisplay(command, "the display has no screens (DISPLAY is " + named + ")", null);
            }
        } catch (java.awt.AWTError | java.awt.HeadlessException | InternalError | UnsatisfiedLinkError e) {
            throw noDisplay(command, "the display cannot be reached (DISPLAY is " + named + ")", e);
        }
    }

    private static UserInputException noDisplay(String command, String why, Throwable cause) {
        return new UserInputException(command + " opens a window and needs a display, but " + why
                + "; use 'spacetow render' for pictures without a display", cause);
    }
}
