// ota-push: over-the-air firmware updates of the wheel-legged robot's leg boards (man ota-push).
#include <iostream>

#include "rig/cli/validators.hpp"
#include "rig/cli/program.hpp"
#include "rig/io/streams.hpp"
#include "rig/ota/commands.hpp"

int main(int argc, char** argv) {
  return rig::cli::run_program("ota-push", [&] {
    CLI::App app{"ota-push: over-the-air firmware updates of the leg boards, and their images"};
    app.footer(R"(examples:
  ota-push -p robot --image joint-1.4.0.rigimg 'leg*.joint*'    update every spring joint, the four legs at once
  ota-push -p robot --image joint-1.4.0.rigimg leg2.joint1 --no-confirm   left on trial for ota-push confirm
  ota-push -p robot --via wifi --image joint-1.4.0.rigimg 'leg*.joint*'   the boards fetch it from our HTTP server, all at once
  ota-push -p robot --resume                                     take up a run that was cut short (its journal)
  ota-push -p robot status 'leg*.joint*'                          each board's boot phase, slots and self-test
  ota-push -p robot confirm leg2.joint1                           keep the image on trial
  ota-push -p robot rollback leg2.joint1                          back to the image the board kept
  ota-push -p robot reboot leg2.joint1                            restart it: an image left on trial is reverted
  ota-push keygen -o rig.key                                     an Ed25519 key pair (rig.key, rig.key.pub)
  ota-push pack joint.bin --board joint --version 1.4.0 --sign rig.key -o joint-1.4.0.rigimg
  ota-push inspect joint-1.4.0.rigimg --key rig.key.pub          the header, the SHA-256 and signature checked
The boards take an update only when stopped: bus-send -p robot estop first.
exit status: 0 ok (every board updated), 1 a board failed (the summary says which and why), 2 usage,
65 bad image, 66 missing image or journal, 74 I/O error)");
    app.fallthrough();
    app.require_subcommand(0, 1);

    // the update (no subcommand), and the link every board command shares
    rig::ota::UpdateJobOptions update;
    rig::ota::RobotLink& link = update.link;
    app.add_option("targets", link.targets, "the boards: leg<l>.joint<j> or a pattern ('leg*.joint*'; joint0 is the hip/wheel board)")
        ->type_name("BOARD...");
    app.add_option("-p,--port", link.port, "the main board's port: a path, tcp:HOST:PORT, VID:PID[:SERIAL] or auto")->type_name("PORT")->capture_default_str();
    app.add_option("--baud", link.serial.baud, "a tty's baud rate (8N1)")->check(rig::cli::integer_between(50, 4000000))->type_name("N")->capture_default_str();
    app.add_option("--timeout", link.timeout_s, "seconds an attempt waits for its answer")
        ->check(rig::cli::number_between(0.001, 60))->type_name("S")->capture_default_str();
    app.add_option("--attempts", link.attempts, "attempts per request")->check(rig::cli::integer_between(1, 100))->type_name("N")->capture_default_str();
    app.add_option("--wait-port", link.wait_port_s, "wait up to S seconds for the port to appear")
        ->check(rig::cli::number_between(0, 3600))->type_name("S")->capture_default_str();
    app.add_flag("--json", link.json, "the report as JSON (rig.ota-push/1, rig.ota-status/1, rig.ota-confirm/1)");
    app.add_option("--image", update.image, "the image to install (ota-push pack)")->type_name("IMAGE");
    app.add_option("--key", update.key, "require the image's signature by this public key")->type_name("KEY.pub");
    app.add_option("--via", update.via, "the transport: bus (chunks through the main board, one board of a leg at a time) or wifi (every board fetches from our HTTP server at once)")
        ->check(rig::cli::one_of({"bus", "wifi"}))->type_name("bus|wifi")->capture_default_str();
    app.add_option("--http-listen", update.http_listen, "--via wifi: where the image server listens, ADDR[:PORT] (port 0: any free one)")
        ->type_name("ADDR[:PORT]")->capture_default_str();
    app.add_option("--http-address", update.http_address, "--via wifi: the server's IPv4 address as the boards reach it (default: the listen address)")
        ->type_name("IP");
    app.add_flag("--no-confirm", update.no_confirm, "leave the new image on trial after its self-test, for ota-push confirm");
    app.add_flag("--force", update.force, "allow a downgrade, or the running version again; rollback: to a kept image newer than the running one");
    app.add_flag("--resume", update.resume, "take up the journal's unfinished update");
    app.add_option("--journal", update.journal, "the run's journal (removed once every board is updated)")->type_name("FILE")->capture_default_str();
    app.add_option("--boot-wait", update.boot_wait_s, "seconds a board may take to come back after its reboot (the swap), and to end its self-test")
        ->check(rig::cli::number_between(0.1, 3600))->type_name("S")->capture_default_str();

    auto* status = app.add_subcommand("status", "each board's boot phase, running and secondary versions, and self-test");
    status->add_option("targets", link.targets, "the boards")->required()->type_name("BOARD...");
    auto* confirm = app.add_subcommand("confirm", "confirm the image each board has on trial");
    confirm->add_option("targets", link.targets, "the boards")->required()->type_name("BOARD...");
    auto* reboot = app.add_subcommand("reboot", "restart each board (its bootloader swaps in a staged image, or reverts one not confirmed), then its status");
    reboot->add_option("targets", link.targets, "the boards")->required()->type_name("BOARD...");
    auto* rollback = app.add_subcommand("rollback", "put back the image each board kept (on trial at a reboot, then its self-test)");
    rollback->add_option("targets", link.targets, "the boards")->required()->type_name("BOARD...");

    rig::ota::PackOptions pack;
    rig::ota::InspectOptions inspect;
    rig::ota::KeygenOptions keygen;
    auto* p = app.add_subcommand("pack", "put a firmware binary behind an image header");
    p->add_option("firmware", pack.firmware, "the board's raw binary, linked for its image slot")->required()->type_name("FIRMWARE.bin");
    p->add_option("--board", pack.board, "joint (default), hip or mainboard")->type_name("BOARD");
    p->add_option("--version", pack.version, "the image's version, MAJOR.MINOR.PATCH")->required()->type_name("X.Y.Z");
    p->add_option("--sign", pack.key, "sign with this secret key (ota-push keygen)")->type_name("KEY");
    p->add_option("-o,--output", pack.output, "the image file ('-': stdout)")->required()->type_name("IMAGE");

    auto* i = app.add_subcommand("inspect", "print an image's header after checking it");
    i->add_option("image", inspect.image, "the image file")->required()->type_name("IMAGE");
    i->add_option("--key", inspect.key, "require a signature by this public key and check it")->type_name("KEY.pub");
    i->add_flag("--json", inspect.json, "the header as JSON (rig.ota-image/1)");

    auto* k = app.add_subcommand("keygen", "make an Ed25519 key pair");
    k->add_option("-o,--output", keygen.output, "the secret key file; the public key goes to FILE.pub")->required()->type_name("FILE");

    rig::cli::parse(app, argc, argv);
    const rig::io::Streams streams{std::cin, std::cout, std::cerr, rig::io::Provenance::of("ota-push", argc, argv)};
    if (p->parsed()) return rig::ota::ota_push_pack(pack, streams);
    if (i->parsed()) return rig::ota::ota_push_inspect(inspect, streams);
    if (k->parsed()) return rig::ota::ota_push_keygen(keygen, streams);
    if (status->parsed()) return rig::ota::ota_push_status(link, streams);
    if (confirm->parsed()) return rig::ota::ota_push_confirm(link, streams);
    if (reboot->parsed()) return rig::ota::ota_push_reboot(link, update.boot_wait_s, streams);
    const bool progress = rig::cli::stderr_is_terminal() && !link.json;
    if (rollback->parsed()) return rig::ota::ota_push_rollback({link, update.boot_wait_s, progress, update.force}, streams);
    update.progress = progress;
    return rig::ota::ota_push_update(update, streams);
  });
}
