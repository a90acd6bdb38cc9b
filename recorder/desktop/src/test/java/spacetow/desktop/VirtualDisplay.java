package spacetow.desktop;

import java.io.BufferedReader;
import java.io.File;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;

/**
 * The X display the window tests run on: the one in {@code DISPLAY} when set, otherwise a virtual
 * X server ({@code Xvfb}) started for the tests when the binary is installed. With neither, the
 * tests are skipped, except under {@code CI=true}, where that is a failure: CI must run them.
 */
final class VirtualDisplay implements AutoCloseable {
    private final String name;
    private final Process server;

    private VirtualDisplay(String name, Process server) {
        this.name = name;
        this.server = server;
    }

    /** A display to use, or a skipped (locally) / failed (CI) test when there is none. */
    static VirtualDisplay acquire() throws IOException, InterruptedException {
        String existing = System.getenv("DISPLAY");
        if (existing != null && !existing.isBlank()) {
            return new VirtualDisplay(existing, null);
        }
        File xvfb = onPath("Xvfb");
        if (xvfb == null) {
            String why = "no DISPLAY and no Xvfb on the PATH (install it: apt-get install -y xvfb)";
            if ("true".equals(System.getenv("CI"))) {
                Assertions.fail("window tests must run in CI, but " + why);
            }
            Assumptions.abort("window tests skipped: " + why);
        }
        // -displayfd 1: the server picks a free display number and writes it to standard output.
        Process process = new ProcessBuilder(xvfb.getPath(), "-displayfd", "1", "-screen", "0", "1600x1000x24",
                "-nolisten", "tcp").redirectError(ProcessBuilder.Redirect.DISCARD).start();
        BufferedReader out = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.US_ASCII));
        String number = out.readLine();
        if (number == null || !number.trim().matches("\\d+")) {
            process.destroy();
            Assertions.fail("Xvfb did not report a display number (got " + number + ")");
        }
        return new VirtualDisplay(":" + number.trim(), process);
    }

    /** The value for {@code DISPLAY}. */
    String name() {
        return name;
    }

    private static File onPath(String binary) {
        String path = System.getenv("PATH");
        if (path == null) {
            return null;
        }
        for (String dir : path.split(File.pathSeparator)) {
            File candidate = new File(dir, binary);
            if (candidate.canExecute()) {
                return candidate;
            }
        }
        return null;
    }

    @Override
    public void close() throws InterruptedException {
        if (server != null) {
            server.destroy();
            if (!server.waitFor(5, TimeUnit.SECONDS)) {
                server.destroyForcibly();
            }
        }
    }
}
