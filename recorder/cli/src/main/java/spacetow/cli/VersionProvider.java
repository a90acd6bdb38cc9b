package spacetow.cli;

import java.io.IOException;
import java.io.InputStream;
import java.util.Properties;
import picocli.CommandLine.IVersionProvider;
import spacetow.trace.TraceFormat;

/**
 * What {@code --version} / {@code -V} print on every command: the product version, the git commit
 * the build was made from (passed by the ./spacetow launcher; "unknown" for a plain Maven build),
 * the trace format versions read and written, and the Java runtime.
 */
final class VersionProvider implements IVersionProvider {
    @Override
    public String[] getVersion() {
        Properties build = build();
        String version = build.getProperty("version", "development");
        String commit = build.getProperty("commit", "unknown");
        return new String[] {
            "spacetow " + version + " (commit " + commit + ")",
            "trace format: writes " + TraceFormat.VERSION + " (" + TraceFormat.VERSION_1 + " with --format-version "
                    + TraceFormat.VERSION_1 + "), reads " + TraceFormat.VERSION_1 + " and " + TraceFormat.VERSION
                    + " (MCAP profile '" + TraceFormat.PROFILE + "')",
            "java: " + System.getProperty("java.version") + " (" + System.getProperty("java.vm.name") + ")",
        };
    }

    private static Properties build() {
        Properties properties = new Properties();
        try (InputStream in = VersionProvider.class.getResourceAsStream("/spacetow/cli/build.properties")) {
            if (in != null) {
                properties.load(in);
            }
        } catch (IOException e) {
            // Only the version line suffers: it says "development" and "unknown".
        }
        return properties;
    }
}
