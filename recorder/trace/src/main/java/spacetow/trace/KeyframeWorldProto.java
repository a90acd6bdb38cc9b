package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.BodyState;
import crappy.dynamics.ConnectorState;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.JointState;
import crappy.dynamics.JointsState;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.dynamics.WarmStartState;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import java.io.IOException;
import spacetow.trace.proto.KeyframeBody;
import spacetow.trace.proto.KeyframeConfig;
import spacetow.trace.proto.KeyframeConnector;
import spacetow.trace.proto.KeyframeContact;
import spacetow.trace.proto.KeyframeContactSettings;
import spacetow.trace.proto.KeyframeJoint;
import spacetow.trace.proto.KeyframeSleepSettings;
import spacetow.trace.proto.KeyframeSoftStep;
import spacetow.trace.proto.KeyframeWorld;

/**
 * A keyframe's engine state as the typed {@code spacetow.KeyframeWorld} message, and that message
 * as the {@code world} object of format 1 (docs/trace-format.md), which keyframe comparisons and
 * restores read in both formats. Going through the message for format 1 as well keeps one list of
 * fields: a format-1 and a format-2 keyframe of one state give the same object.
 */
final class KeyframeWorldProto {
    private KeyframeWorldProto() {
    }

    /** The message for {@code state}. */
    static KeyframeWorld of(WorldState state) {
        KeyframeWorld.Builder world = KeyframeWorld.newBuilder().setUpdateCount(state.updateCount())
                .setTimeBase(state.timeBase()).setTimeBaseCount(state.timeBaseCount())
                .setTimeDeltaT(state.timeDeltaT()).setStateHash(state.stateHash()).setConfig(config(state.config()))
                .setNextBodyId(state.dynamics().nextBodyId()).setNextConnectorId(state.dynamics().nextConnectorId());
        for (BodyState b : state.dynamics().bodies()) {
            world.addBodies(KeyframeBody.newBuilder().setId(b.body().id()).setCenterX(b.centerX())
                    .setCenterY(b.centerY()).setAngle(b.angle()).setVx(b.vx()).setVy(b.vy()).setAngularVelocity(b.w())
                    .setPendingForceX(b.pendingForceX()).setPendingForceY(b.pendingForceY())
                    .setPendingTorque(b.pendingTorque()).setPositionFrozen(b.positionFrozen())
                    .setRotationFrozen(b.rotationFrozen()).setIntangible(b.intangible()).setTags(b.tags())
                    .setCanCollideWith(b.canCollideWith()).setAsleep(b.asleep()).setStillTime(b.stillTime()));
        }
        for (ConnectorState c : state.dynamics().connectors()) {
            world.addConnectors(KeyframeConnector.newBuilder().setId(c.connector().id())
                    .setBodyA(c.connector().bodyA().id()).setBodyB(c.connector().bodyB().id())
                    .setLength(c.length()).setTension(c.tension()));
        }
        for (WarmStartState.Point p : state.contacts().points()) {
            world.addContacts(KeyframeContact.newBuilder().setPairKey(p.pairKey()).setFeatureId(p.featureId())
                    .setNormalImpulse(p.normalImpulse()).setTangentImpulse(p.tangentImpulse())
                    .setAnchored(p.anchored()).setAnchorAx(p.anchorAx()).setAnchorAy(p.anchorAy())
                    .setAnchorBx(p.anchorBx()).setAnchorBy(p.anchorBy()));
        }
        JointsState joints = state.dynamics().joints();
        world.setNextJointId(joints.nextJointId()).setJointLastH(joints.lastH());
        for (JointState j : joints.joints()) {
            KeyframeJoint.Builder joint = KeyframeJoint.newBuilder().setId(j.joint().id());
            for (double impulse : j.impulses()) {
                joint.addImpulses(impulse);
            }
            world.addJoints(joint);
        }
        return world.build();
    }

    /** The configuration message: contact and sleep settings only when not the default, as in JSON. */
    static KeyframeConfig config(WorldConfig config) {
        KeyframeConfig.Builder c = KeyframeConfig.newBuilder().setGravityX(config.gravity().x())
                .setGravityY(config.gravity().y()).setDeltaT(config.deltaT()).setIterations(config.iterations())
                .setSubsteps(config.substeps()).setIntegrator(config.integrator().name());
        ContactSettings contacts = config.contacts();
        if (!contacts.isDefault()) {
            KeyframeContactSettings.Builder settings = KeyframeContactSettings.newBuilder()
                    .setVelocityPasses(contacts.velocityPasses()).setPositionPasses(contacts.positionPasses())
                    .setImpulseTiming(contacts.timing().name());
            SoftStep soft = contacts.softStep();
            if (!soft.equals(SoftStep.OFF)) {
                settings.setSoftStep(KeyframeSoftStep.newBuilder().setEnabled(soft.enabled())
                        .setContactHertz(soft.contactHertz()).setContactDampingRatio(soft.dampingRatio())
                        .setPushOutSpeed(soft.pushOutSpeed()).setRelax(soft.relax()));
            }
            c.setContactSettings(settings);
        }
        SleepSettings sleep = config.sleep();
        if (!sleep.isDefault()) {
            c.setSleepSettings(KeyframeSleepSettings.newBuilder().setSleep(sleep.enabled())
                    .setLinearTolerance(sleep.linearTolerance()).setAngularTolerance(sleep.angularTolerance())
                    .setTimeToSleep(sleep.timeToSleep()));
        }
        return c.build();
    }

    /** The soft step of a contact-settings message: {@link SoftStep#OFF} when it has none. */
    private static SoftStep softStep(KeyframeContactSettings settings) {
        if (!settings.hasSoftStep()) {
            return SoftStep.OFF;
        }
        KeyframeSoftStep s = settings.getSoftStep();
        return new SoftStep(s.getEnabled(), s.getContactHertz(), s.getContactDampingRatio(), s.getPushOutSpeed(),
                s.getRelax());
    }

    /** The configuration a message describes; {@code where} names it in errors. */
    static WorldConfig config(KeyframeConfig c, String where) {
        try {
            ContactSettings contacts = !c.hasContactSettings() ? ContactSettings.DEFAULT
                    : new ContactSettings(c.getContactSettings().getVelocityPasses(),
                            c.getContactSettings().getPositionPasses(),
                            ImpulseTiming.valueOf(c.getContactSettings().getImpulseTiming()),
                            softStep(c.getContactSettings()));
            KeyframeSleepSettings s = c.getSleepSettings();
            SleepSettings sleep = !c.hasSleepSettings() ? SleepSettings.OFF
                    : new SleepSettings(s.getSleep(), s.getLinearTolerance(), s.getAngularTolerance(), s.getTimeToSleep());
            return new WorldConfig(new Vec2(c.getGravityX(), c.getGravityY()), c.getDeltaT(), c.getIterations(),
                    c.getSubsteps(), Integrator.valueOf(c.getIntegrator()), contacts, sleep);
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ".config: " + e.getMessage(), e);
        }
    }

    /** Writes {@code w} as the format-1 {@code world} object: doubles as raw bits, {@code ...Bits}. */
    static void writeJson(JsonGenerator g, KeyframeWorld w, String where) throws IOException {
        g.writeStartObject();
        g.writeNumberField("updateCount", w.getUpdateCount());
        bits(g, "timeBase", w.getTimeBase());
        g.writeNumberField("timeBaseCount", w.getTimeBaseCount());
        bits(g, "timeDeltaT", w.getTimeDeltaT());
        g.writeStringField("stateHash", DoubleBits.hex64(w.getStateHash()));
        g.writeFieldName("config");
        ConfigJson.write(g, config(w.getConfig(), where));
        g.writeNumberField("nextBodyId", w.getNextBodyId());
        g.writeNumberField("nextConnectorId", w.getNextConnectorId());
        g.writeArrayFieldStart("bodies");
        for (KeyframeBody b : w.getBodiesList()) {
            writeBody(g, b);
        }
        g.writeEndArray();
        g.writeArrayFieldStart("connectors");
        for (KeyframeConnector c : w.getConnectorsList()) {
            g.writeStartObject();
            g.writeNumberField("id", c.getId());
            g.writeNumberField("bodyA", c.getBodyA());
            g.writeNumberField("bodyB", c.getBodyB());
            bits(g, "length", c.getLength());
            bits(g, "tension", c.getTension());
            g.writeEndObject();
        }
        g.writeEndArray();
        writeJoints(g, w);
        g.writeArrayFieldStart("contacts");
        for (KeyframeContact p : w.getContactsList()) {
            writeContact(g, p);
        }
        g.writeEndArray();
        g.writeEndObject();
    }

    /** Only a world that has had joints writes them, so keyframes of worlds without read as before. */
    private static void writeJoints(JsonGenerator g, KeyframeWorld w) throws IOException {
        if (w.getJointsCount() == 0 && w.getNextJointId() == 0) {
            return;
        }
        g.writeNumberField("nextJointId", w.getNextJointId());
        bits(g, "jointLastH", w.getJointLastH());
        g.writeArrayFieldStart("joints");
        for (KeyframeJoint j : w.getJointsList()) {
            g.writeStartObject();
            g.writeNumberField("id", j.getId());
            g.writeArrayFieldStart("impulseBits");
            for (double impulse : j.getImpulsesList()) {
                g.writeString(DoubleBits.hex(impulse));
            }
            g.writeEndArray();
            g.writeEndObject();
        }
        g.writeEndArray();
    }

    private static void writeBody(JsonGenerator g, KeyframeBody b) throws IOException {
        g.writeStartObject();
        g.writeNumberField("id", b.getId());
        bits(g, "centerX", b.getCenterX());
        bits(g, "centerY", b.getCenterY());
        bits(g, "angle", b.getAngle());
        bits(g, "vx", b.getVx());
        bits(g, "vy", b.getVy());
        bits(g, "angularVelocity", b.getAngularVelocity());
        bits(g, "pendingForceX", b.getPendingForceX());
        bits(g, "pendingForceY", b.getPendingForceY());
        bits(g, "pendingTorque", b.getPendingTorque());
        g.writeBooleanField("positionFrozen", b.getPositionFrozen());
        g.writeBooleanField("rotationFrozen", b.getRotationFrozen());
        g.writeBooleanField("intangible", b.getIntangible());
        g.writeNumberField("tags", b.getTags());
        g.writeNumberField("canCollideWith", b.getCanCollideWith());
        // only a body that has ever been still under sleeping carries these, so older keyframes read the same
        if (b.getAsleep() || Double.doubleToRawLongBits(b.getStillTime()) != 0L) {
            g.writeBooleanField("asleep", b.getAsleep());
            bits(g, "stillTime", b.getStillTime());
        }
        g.writeEndObject();
    }

    private static void writeContact(JsonGenerator g, KeyframeContact p) throws IOException {
        g.writeStartObject();
        g.writeStringField("pairKey", DoubleBits.hex64(p.getPairKey()));
        g.writeNumberField("featureId", p.getFeatureId());
        bits(g, "normalImpulse", p.getNormalImpulse());
        bits(g, "tangentImpulse", p.getTangentImpulse());
        g.writeBooleanField("anchored", p.getAnchored());
        bits(g, "anchorAx", p.getAnchorAx());
        bits(g, "anchorAy", p.getAnchorAy());
        bits(g, "anchorBx", p.getAnchorBx());
        bits(g, "anchorBy", p.getAnchorBy());
        g.writeEndObject();
    }

    private static void bits(JsonGenerator g, String name, double value) throws IOException {
        g.writeStringField(name + "Bits", DoubleBits.hex(value));
    }

    /** The message a format-1 {@code world} object describes ({@code trace upgrade}). */
    static KeyframeWorld fromJson(JsonNode world, String where) {
        KeyframeWorld.Builder w = KeyframeWorld.newBuilder()
                .setUpdateCount(TraceJson.integer(world, "updateCount", where))
                .setTimeBase(TraceJson.exact(world, "timeBase", where))
                .setTimeBaseCount(TraceJson.integer(world, "timeBaseCount", where))
                .setTimeDeltaT(TraceJson.exact(world, "timeDeltaT", where))
                .setStateHash(DoubleBits.parse64(TraceJson.text(world, "stateHash", where), where + ".stateHash"))
                .setConfig(config(ConfigJson.read(TraceJson.child(world, "config", where), where + ".config")))
                .setNextBodyId((int) TraceJson.integer(world, "nextBodyId", where))
                .setNextConnectorId((int) TraceJson.integer(world, "nextConnectorId", where));
        for (JsonNode b : TraceJson.child(world, "bodies", where)) {
            String at = where + ".bodies[" + w.getBodiesCount() + "]";
            w.addBodies(KeyframeBody.newBuilder().setId((int) TraceJson.integer(b, "id", at))
                    .setCenterX(TraceJson.exact(b, "centerX", at)).setCenterY(TraceJson.exact(b, "centerY", at))
                    .setAngle(TraceJson.exact(b, "angle", at)).setVx(TraceJson.exact(b, "vx", at))
                    .setVy(TraceJson.exact(b, "vy", at)).setAngularVelocity(TraceJson.exact(b, "angularVelocity", at))
                    .setPendingForceX(TraceJson.exact(b, "pendingForceX", at))
                    .setPendingForceY(TraceJson.exact(b, "pendingForceY", at))
                    .setPendingTorque(TraceJson.exact(b, "pendingTorque", at))
                    .setPositionFrozen(b.path("positionFrozen").asBoolean())
                    .setRotationFrozen(b.path("rotationFrozen").asBoolean())
                    .setIntangible(b.path("intangible").asBoolean()).setTags((int) TraceJson.integer(b, "tags", at))
                    .setCanCollideWith((int) TraceJson.integer(b, "canCollideWith", at))
                    .setAsleep(b.path("asleep").asBoolean())
                    .setStillTime(b.has("stillTimeBits") ? TraceJson.exact(b, "stillTime", at) : 0.0));
        }
        for (JsonNode c : TraceJson.child(world, "connectors", where)) {
            String at = where + ".connectors[" + w.getConnectorsCount() + "]";
            w.addConnectors(KeyframeConnector.newBuilder().setId((int) TraceJson.integer(c, "id", at))
                    .setBodyA((int) TraceJson.integer(c, "bodyA", at)).setBodyB((int) TraceJson.integer(c, "bodyB", at))
                    .setLength(TraceJson.exact(c, "length", at)).setTension(TraceJson.exact(c, "tension", at)));
        }
        for (JsonNode p : TraceJson.child(world, "contacts", where)) {
            String at = where + ".contacts[" + w.getContactsCount() + "]";
            w.addContacts(KeyframeContact.newBuilder()
                    .setPairKey(DoubleBits.parse64(TraceJson.text(p, "pairKey", at), at + ".pairKey"))
                    .setFeatureId((int) TraceJson.integer(p, "featureId", at))
                    .setNormalImpulse(TraceJson.exact(p, "normalImpulse", at))
                    .setTangentImpulse(TraceJson.exact(p, "tangentImpulse", at))
                    .setAnchored(p.path("anchored").asBoolean()).setAnchorAx(TraceJson.exact(p, "anchorAx", at))
                    .setAnchorAy(TraceJson.exact(p, "anchorAy", at)).setAnchorBx(TraceJson.exact(p, "anchorBx", at))
                    .setAnchorBy(TraceJson.exact(p, "anchorBy", at)));
        }
        readJoints(world, w, where);
        return w.build();
    }

    private static void readJoints(JsonNode world, KeyframeWorld.Builder w, String where) {
        if (!world.has("joints")) {
            return;
        }
        w.setNextJointId((int) TraceJson.integer(world, "nextJointId", where))
                .setJointLastH(TraceJson.exact(world, "jointLastH", where));
        for (JsonNode j : TraceJson.child(world, "joints", where)) {
            String at = where + ".joints[" + w.getJointsCount() + "]";
            KeyframeJoint.Builder joint = KeyframeJoint.newBuilder().setId((int) TraceJson.integer(j, "id", at));
            JsonNode impulses = j.path("impulseBits");
            for (int i = 0; i < impulses.size(); i++) {
                joint.addImpulses(DoubleBits.parse(impulses.get(i).asText(), at + ".impulseBits[" + i + "]"));
            }
            w.addJoints(joint);
        }
    }
}
