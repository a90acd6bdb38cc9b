package spacetow.trace;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Properties;

/** The engine version recorded in run metadata: the build's project version, from a filtered resource. */
final class Versions {
    private static final String ENGINE = load();

    private Versions() {
    }

    static String engine() {
        return ENGINE;
    }

    private static String load() {
        Properties properties = new Properties();
        try (InputStream in = Versions.class.getResourceAsStream("/spacetow/trace/version.properties")) {
            if (in == null) {
                return "unknown";
            }
            properties.load(in);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read version.properties", e);
        }
        return "crappy " + properties.getProperty("version", "unknown");
    }
}
