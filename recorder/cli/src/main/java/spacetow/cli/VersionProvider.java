package spacetow.cli;

import picocli.CommandLine.IVersionProvider;

/** Reports the harness version from the jar manifest, or "development" when run from classes. */
final class VersionProvider implements IVersionProvider {
    @Override
    public String[] getVersion() {
        String version = SpaceTowCommand.class.getPackage().getImplementationVersion();
        return new String[] {"spacetow " + (version == null ? "development" : version)};
    }
}
